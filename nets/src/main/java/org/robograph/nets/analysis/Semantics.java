package org.robograph.nets.analysis;

/**
 * A firing rule over markings packed in {@code words()} longs, as the explorer needs it. Implementations
 * adapt {@link org.robograph.nets.model.FiringRule} (binary) or the P/T counter rule; none allocates once
 * built. An instance may keep scratch space for {@link #successors}: one thread at a time, and
 * {@link #forThread} for each other thread.
 */
interface Semantics {
    /** An instance for one more exploring thread: the same rule, sharing its tables, with scratch space of its own. */
    Semantics forThread();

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

    /**
     * Every successor of {@code marking}, in increasing transition order: the {@code i}-th goes to
     * {@code out[(at + i) * words() ..]} and the transition reaching it to {@code transitions[at + i]}; the
     * arrays have room for {@code transitionCount()} successors from {@code at}. Returns how many, or -1 when
     * a successor cannot be represented (a P/T counter overflow). Exactly the transitions {@link #isEnabled}
     * accepts, each fired as {@link #fire} does.
     */
    int successors(long[] marking, long[] out, int[] transitions, int at);

    /** Tokens on {@code place} in {@code marking}. */
    long tokens(long[] marking, int place);

    /** NET-FORMAT.md clause 6, or false for plain P/T nets that know no proper ending. */
    boolean isEnded(long[] marking);

    /** Whether the net has a notion of proper ending at all. */
    boolean hasEndings();
}
