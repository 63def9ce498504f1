package org.robograph.nets.analysis;

/**
 * A firing rule over markings packed in {@code words()} longs, as the explorer needs it. Implementations
 * adapt {@link org.robograph.nets.model.FiringRule} (binary) or the P/T counter rule; none allocates.
 */
interface Semantics {
    int words();

    int placeCount();

    int transitionCount();

    /** Writes the initial marking into {@code out[0..words)}. */
    void initial(long[] out);

    boolean isEnabled(long[] marking, int transition);

    /** Words in a transition mask: {@code (transitionCount() + 63) / 64}. */
    default int transitionWords() {
        return (transitionCount() + 63) >>> 6;
    }

    /**
     * Writes into {@code mask} a superset of the transitions enabled in {@code marking} (bit {@code t} of word
     * {@code t / 64}); the explorer asks {@link #isEnabled} only about these.
     */
    default void candidates(long[] marking, long[] mask) {
        java.util.Arrays.fill(mask, -1L);
        int tail = transitionCount() & 63;
        if (tail != 0) {
            mask[mask.length - 1] = (1L << tail) - 1;
        }
    }

    /**
     * Fires an enabled transition in place. Returns false, leaving {@code marking} unspecified, when the
     * successor cannot be represented (a P/T counter overflow).
     */
    boolean fire(long[] marking, int transition);

    /** Tokens on {@code place} in {@code marking}. */
    long tokens(long[] marking, int place);

    /** NET-FORMAT.md clause 6, or false for plain P/T nets that know no proper ending. */
    boolean isEnded(long[] marking);

    /** Whether the net has a notion of proper ending at all. */
    boolean hasEndings();
}
