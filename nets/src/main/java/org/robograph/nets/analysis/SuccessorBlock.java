package org.robograph.nets.analysis;

/**
 * The successors of a run of consecutive states, prepared for the explorer to number: generated into one
 * buffer, hashed, and looked up in the visited set, the home slots of all touched first in one loop so that
 * their cache misses overlap. Any exploring thread may {@link #prepare} a block; only the thread that
 * numbers states commits it, in block order. The look-ups are a hint: a successor "not found" may have been
 * added since (by an earlier block, or earlier in this one), so the committing thread looks again before
 * adding it; a state found stays found. (Finding repeats within a block in a small local table first saved
 * 7% of the look-ups on philosophers_20 and cost more than it saved.) The buffers are allocated once and
 * reused block after block.
 */
final class SuccessorBlock {
    /** No overflow. */
    static final int NONE = -1;

    private final int words;
    private final int capacity;
    /** successor {@code i}'s marking at {@code [i * words ..]}, the transition that reaches it, its hash */
    final long[] marking;
    final int[] transition;
    final int[] hash;
    /** successor {@code i}'s state when the look-up found it, else -1 */
    final int[] resolved;
    /** the successors the look-up did not find, {@code missing[0 .. missingCount)} */
    final int[] missing;
    int missingCount;
    /** the successors of state {@code from + j} are {@code first[j] .. first[j + 1]} */
    final int[] first;
    private final long[] current;

    private int from;
    private int states;
    private int overflow = NONE;
    // what the cache-warming loads read, kept so that the JIT cannot drop them
    private long touched;

    SuccessorBlock(int capacity, int maxStates, int words) {
        this.words = words;
        this.capacity = capacity;
        marking = new long[capacity * words];
        transition = new int[capacity];
        hash = new int[capacity];
        resolved = new int[capacity];
        missing = new int[capacity];
        first = new int[maxStates + 1];
        current = new long[words];
    }

    /** Bytes a block of {@code capacity} successors and {@code maxStates} states takes. */
    static long bytes(long capacity, int maxStates, int words) {
        return capacity * (8L * words + 16) + (maxStates + 1) * 4L + words * 8L;
    }

    int capacity() {
        return capacity;
    }

    /** First state of the block. */
    int from() {
        return from;
    }

    /** States prepared: {@code from() .. from() + states() - 1}. */
    int states() {
        return states;
    }

    /** The state whose successor could not be represented (it ends the block), or {@link #NONE}. */
    int overflow() {
        return overflow;
    }

    /**
     * Generates, hashes and looks up the successors of states {@code from .. to - 1}, which must all be
     * numbered already; room for the worst case of every one of them is the caller's business. Stops at a
     * state whose successor the semantics cannot represent.
     */
    void prepare(Semantics semantics, StateSpace space, MarkingTable table, int from, int to) {
        this.from = from;
        this.overflow = NONE;
        int n = 0;
        int used = 0;
        for (int s = from; s < to; s++) {
            space.marking(s, current);
            int k = semantics.successors(current, marking, transition, used);
            if (k < 0) {
                overflow = s;
                break;
            }
            first[n++] = used;
            used += k;
        }
        first[n] = used;
        states = n;
        for (int i = 0; i < used; i++) {
            hash[i] = MarkingTable.hash(marking, i * words, words);
        }
        // touch all home slots in a loop without branches, so that their cache and TLB misses overlap
        // instead of coming one after the other; then look each one up
        long sink = 0;
        for (int i = 0; i < used; i++) {
            sink += table.touch(hash[i]);
        }
        int m = 0;
        for (int i = 0; i < used; i++) {
            int slot = table.find(marking, i * words, hash[i]);
            if (slot >= 0) {
                resolved[i] = table.state(slot);
            } else {
                resolved[i] = -1;
                missing[m++] = i;
            }
        }
        missingCount = m;
        touched += sink;
    }
}
