package org.robograph.nets.analysis;

/**
 * The successors of a run of consecutive states, prepared for the explorer to number: generated into one
 * buffer, hashed, repeats within the block marked (siblings share many successors), and each first occurrence
 * looked up in the visited set. Any exploring thread may {@link #prepare} a block; only the thread that
 * numbers states commits it, in block order. Its look-ups are a hint: a successor "not found" may have been
 * added since, so the committing thread looks again before adding it; a state found stays found.
 * The buffers are allocated once and reused block after block.
 */
final class SuccessorBlock {
    /** No state found, or no overflow. */
    static final int NONE = -1;

    private final int words;
    private final int capacity;
    /** successor {@code i}'s marking at {@code [i * words ..]}, the transition that reaches it, its hash */
    final long[] marking;
    final int[] transition;
    final int[] hash;
    /** the first successor in this block equal to successor {@code i} ({@code i} itself for a first occurrence) */
    final int[] firstSeen;
    /** for a first occurrence, the state the look-up found, or {@link #NONE} */
    final int[] found;
    /** successor {@code i}'s state, filled in by the committing thread */
    final int[] target;
    /** the successors of state {@code from + j} are {@code first[j] .. first[j + 1]} */
    final int[] first;
    private final int[] uniqueAt;
    private final int[] local;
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
        firstSeen = new int[capacity];
        found = new int[capacity];
        target = new int[capacity];
        first = new int[maxStates + 1];
        uniqueAt = new int[capacity];
        local = new int[Integer.highestOneBit(capacity * 2 - 1) * 2];
        current = new long[words];
    }

    /** Bytes a block of {@code capacity} successors and {@code maxStates} states takes. */
    static long bytes(long capacity, int maxStates, int words) {
        return capacity * (8L * words + 28 + 8) + (maxStates + 1) * 4L + words * 8L;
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
        int unique = markRepeats(used);
        // touch the home slots of all first occurrences in a loop without branches, so that their cache and
        // TLB misses overlap instead of coming one after the other; then look each one up
        long sink = 0;
        for (int q = 0; q < unique; q++) {
            sink += table.touch(hash[uniqueAt[q]]);
        }
        for (int q = 0; q < unique; q++) {
            int i = uniqueAt[q];
            int slot = table.find(marking, i * words, hash[i]);
            found[i] = slot >= 0 ? table.state(slot) : NONE;
        }
        touched += sink;
    }

    /** Hashes successors {@code 0 .. used - 1}, fills {@link #firstSeen}; returns how many are first occurrences. */
    private int markRepeats(int used) {
        int localMask = Integer.highestOneBit(Math.max(1, used) * 2 - 1) * 2 - 1;
        int unique = 0;
        for (int i = 0; i < used; i++) {
            int h = MarkingTable.hash(marking, i * words, words);
            hash[i] = h;
            int ls = (h ^ (h >>> 16)) & localMask;
            while (true) {
                int j = local[ls] - 1;
                if (j < 0) {
                    local[ls] = i + 1;
                    firstSeen[i] = i;
                    uniqueAt[unique++] = i;
                    break;
                }
                if (hash[j] == h && sameSuccessor(i, j)) {
                    firstSeen[i] = j;
                    break;
                }
                ls = (ls + 1) & localMask;
            }
        }
        java.util.Arrays.fill(local, 0, localMask + 1, 0);
        return unique;
    }

    private boolean sameSuccessor(int i, int j) {
        int a = i * words;
        int b = j * words;
        for (int w = 0; w < words; w++) {
            if (marking[a + w] != marking[b + w]) {
                return false;
            }
        }
        return true;
    }
}
