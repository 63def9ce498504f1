package org.robograph.nets.analysis;

import java.util.Arrays;

/**
 * The reachability graph, explored breadth-first: markings packed in one flat {@code long[]} arena
 * (state {@code i} at {@code [i * words, (i + 1) * words)}), an open-addressing hash set of state
 * indexes, a parent pointer and parent transition per state (shortest firing sequences), and successor
 * lists in compressed-row form (states are expanded in index order, so their edges are contiguous).
 * No object per state. Bounded by {@link Limits}: when a bound is hit the graph holds the states found
 * so far and {@link #complete()} is false.
 */
final class StateSpace {
    private static final int NONE = -1;
    private static final long MAX_ARRAY = Integer.MAX_VALUE - 16;

    private final Semantics semantics;
    private final int words;
    private final long memoryBudget;
    private final long maxStates;

    private long[] arena;
    private int[] hashes;
    private int[] parent;
    private int[] parentTransition;
    private int[] table;
    private int tableMask;
    private int count;

    private int[] edgeStart;
    private int[] edgeTarget;
    private int[] edgeTransition;
    private long edgeCount;

    private int expanded;
    private boolean complete;
    private String stopReason = "";
    private int overflowState = NONE;
    private int overflowTransition = NONE;
    private long nanos;

    private StateSpace(Semantics semantics, Limits limits) {
        this.semantics = semantics;
        this.words = semantics.words();
        this.maxStates = Math.min(limits.maxStates(), MAX_ARRAY / Math.max(1, words));
        Runtime rt = Runtime.getRuntime();
        long free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        this.memoryBudget = Math.min(limits.maxMemory(), (long) (free * 0.85));
    }

    static StateSpace explore(Semantics semantics, Limits limits) {
        StateSpace s = new StateSpace(semantics, limits);
        long start = System.nanoTime();
        try {
            s.run();
        } catch (OutOfMemoryError e) {
            // a last resort: the budget normally stops us first; the arrays are still consistent
            s.complete = false;
            s.stopReason = "the JVM ran out of memory (raise -Xmx or lower --max-memory)";
        }
        s.nanos = System.nanoTime() - start;
        return s;
    }

    private long bytes() {
        long b = (long) arena.length * 8 + (long) hashes.length * 4 * 3 + (long) table.length * 4;
        b += (long) edgeStart.length * 4 + (long) edgeTarget.length * 8;
        return b;
    }

    private boolean fits(long extraBytes) {
        return bytes() + extraBytes <= memoryBudget;
    }

    private void run() {
        int initialCapacity = 1024;
        arena = new long[initialCapacity * words];
        hashes = new int[initialCapacity];
        parent = new int[initialCapacity];
        parentTransition = new int[initialCapacity];
        table = new int[initialCapacity * 2];
        tableMask = table.length - 1;
        edgeStart = new int[initialCapacity + 1];
        edgeTarget = new int[initialCapacity * 4];
        edgeTransition = new int[initialCapacity * 4];

        long[] cur = new long[words];
        long[] next = new long[words];
        semantics.initial(cur);
        insert(cur, NONE, NONE);
        int tc = semantics.transitionCount();
        int e = 0;
        for (int s = 0; s < count; s++) {
            System.arraycopy(arena, s * words, cur, 0, words);
            edgeStart[s] = e;
            for (int t = 0; t < tc; t++) {
                if (!semantics.isEnabled(cur, t)) {
                    continue;
                }
                System.arraycopy(cur, 0, next, 0, words);
                if (!semantics.fire(next, t)) {
                    overflowState = s;
                    overflowTransition = t;
                    stop(s, "a token count exceeds the counter width (a place may be unbounded)");
                    return;
                }
                int target = lookup(next);
                if (target == NONE) {
                    if (count >= maxStates) {
                        stop(s, "max-states (" + maxStates + ") reached");
                        return;
                    }
                    if (!ensureStateCapacity()) {
                        stop(s, "max-memory reached after " + count + " states");
                        return;
                    }
                    target = insert(next, s, t);
                }
                if (e == edgeTarget.length && !growEdges()) {
                    stop(s, "max-memory reached after " + count + " states (edges)");
                    return;
                }
                edgeTarget[e] = target;
                edgeTransition[e] = t;
                e++;
            }
            edgeStart[s + 1] = e;
            edgeCount = e;
            expanded = s + 1;
        }
        complete = true;
    }

    private void stop(int state, String reason) {
        complete = false;
        stopReason = reason;
        expanded = state;
        edgeCount = edgeStart[state];
    }

    private boolean ensureStateCapacity() {
        if (count < hashes.length && (long) count * 2 < table.length) {
            return true;
        }
        if (count >= hashes.length) {
            long n = Math.min(MAX_ARRAY / Math.max(1, words), (long) hashes.length * 2);
            if (n <= count) {
                return false;
            }
            long extra = (n - hashes.length) * (8L * words + 12 + 4);
            if (!fits(extra)) {
                n = hashes.length + (memoryBudget - bytes()) / (8L * words + 16);
                if (n <= count + 1) {
                    return false;
                }
            }
            int cap = (int) n;
            arena = Arrays.copyOf(arena, cap * words);
            hashes = Arrays.copyOf(hashes, cap);
            parent = Arrays.copyOf(parent, cap);
            parentTransition = Arrays.copyOf(parentTransition, cap);
            edgeStart = Arrays.copyOf(edgeStart, cap + 1);
        }
        if ((long) count * 2 >= table.length) {
            if (table.length >= 1 << 30 || !fits((long) table.length * 4)) {
                return false;
            }
            rehash(table.length * 2);
        }
        return true;
    }

    private boolean growEdges() {
        long n = Math.min(MAX_ARRAY, (long) edgeTarget.length * 2);
        if (n <= edgeTarget.length) {
            return false;
        }
        if (!fits((n - edgeTarget.length) * 8)) {
            n = edgeTarget.length + (memoryBudget - bytes()) / 8;
            if (n <= edgeTarget.length + 1) {
                return false;
            }
        }
        edgeTarget = Arrays.copyOf(edgeTarget, (int) n);
        edgeTransition = Arrays.copyOf(edgeTransition, (int) n);
        return true;
    }

    private void rehash(int size) {
        table = new int[size];
        tableMask = size - 1;
        for (int i = 0; i < count; i++) {
            int slot = hashes[i] & tableMask;
            while (table[slot] != 0) {
                slot = (slot + 1) & tableMask;
            }
            table[slot] = i + 1;
        }
    }

    private static int hash(long[] m, int words) {
        long h = 0x9E3779B97F4A7C15L;
        for (int w = 0; w < words; w++) {
            h = (h ^ m[w]) * 0xBF58476D1CE4E5B9L;
            h ^= h >>> 31;
        }
        return (int) (h ^ (h >>> 32));
    }

    private int lookup(long[] m) {
        int h = hash(m, words);
        int slot = h & tableMask;
        while (true) {
            int entry = table[slot];
            if (entry == 0) {
                return NONE;
            }
            int idx = entry - 1;
            if (hashes[idx] == h && equalsAt(idx, m)) {
                return idx;
            }
            slot = (slot + 1) & tableMask;
        }
    }

    private boolean equalsAt(int idx, long[] m) {
        int base = idx * words;
        for (int w = 0; w < words; w++) {
            if (arena[base + w] != m[w]) {
                return false;
            }
        }
        return true;
    }

    private int insert(long[] m, int from, int transition) {
        int idx = count++;
        int h = hash(m, words);
        System.arraycopy(m, 0, arena, idx * words, words);
        hashes[idx] = h;
        parent[idx] = from;
        parentTransition[idx] = transition;
        int slot = h & tableMask;
        while (table[slot] != 0) {
            slot = (slot + 1) & tableMask;
        }
        table[slot] = idx + 1;
        return idx;
    }

    Semantics semantics() {
        return semantics;
    }

    /** Stored markings (all reachable when complete; otherwise those found so far). */
    int stateCount() {
        return count;
    }

    /** States whose successors were all generated: {@code 0..expanded()-1}. */
    int expanded() {
        return expanded;
    }

    long edgeCount() {
        return edgeCount;
    }

    boolean complete() {
        return complete;
    }

    String stopReason() {
        return stopReason;
    }

    long nanos() {
        return nanos;
    }

    long memoryBytes() {
        return bytes();
    }

    /** The state and transition whose firing overflowed a counter, or -1. */
    int overflowState() {
        return overflowState;
    }

    int overflowTransition() {
        return overflowTransition;
    }

    void marking(int state, long[] out) {
        System.arraycopy(arena, state * words, out, 0, words);
    }

    long tokens(int state, int place, long[] scratch) {
        marking(state, scratch);
        return semantics.tokens(scratch, place);
    }

    int edgeBegin(int state) {
        return edgeStart[state];
    }

    int edgeEnd(int state) {
        return edgeStart[state + 1];
    }

    int edgeTarget(int edge) {
        return edgeTarget[edge];
    }

    int edgeTransition(int edge) {
        return edgeTransition[edge];
    }

    /** The shortest firing sequence (transition indexes) from the initial marking to {@code state}. */
    int[] pathTo(int state) {
        int n = 0;
        for (int s = state; parent[s] != NONE; s = parent[s]) {
            n++;
        }
        int[] path = new int[n];
        for (int s = state; parent[s] != NONE; s = parent[s]) {
            path[--n] = parentTransition[s];
        }
        return path;
    }

    /** Bytes still available under the budget, for the SCC pass. */
    long remainingBudget() {
        return memoryBudget - bytes();
    }
}
