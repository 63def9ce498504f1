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
