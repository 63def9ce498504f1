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
    /** No overflow. */
    static final int NONE = -1;

    private final int words;
    private final int capacity;
    /** successor {@code i}'s marking at {@code [i * words ..]}, the transition that reaches it, its hash */
    final long[] marking;
    final int[] transition;
    final int[] hash;
    /**
     * Successor {@code i}'s state when known ({@code >= 0}: the look-up found it or its first occurrence in
     * the block); otherwise {@code -1 - j} for its first occurrence {@code j} in the block, {@code j == i} for
     * a first occurrence the look-up did not find.
     */
    final int[] resolved;
    /** the unresolved first occurrences, {@code missing[0 .. missingCount)} */
    final int[] missing;
    int missingCount;
    /** successor {@code i}'s state, filled in by the committing thread for the unresolved first occurrences */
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
        resolved = new int[capacity];
        missing = new int[capacity];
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
        int m = 0;
        for (int q = 0; q < unique; q++) {
            int i = uniqueAt[q];
            int slot = table.find(marking, i * words, hash[i]);
            if (slot >= 0) {
                resolved[i] = table.state(slot);
            } else {
                missing[m++] = i;
            }
        }
        missingCount = m;
        // repeats of a first occurrence that was found are found too
        for (int i = 0; i < used; i++) {
            int r = resolved[i];
            if (r < 0 && -1 - r != i && resolved[-1 - r] >= 0) {
                resolved[i] = resolved[-1 - r];
            }
        }
        touched += sink;
    }

    /**
     * Hashes successors {@code 0 .. used - 1} and points each at its first occurrence ({@link #resolved}
     * {@code = -1 - j}); returns how many are first occurrences, listed in {@code uniqueAt}.
     */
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
                    resolved[i] = -1 - i;
                    uniqueAt[unique++] = i;
                    break;
                }
                if (hash[j] == h && sameSuccessor(i, j)) {
                    resolved[i] = -1 - j;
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
