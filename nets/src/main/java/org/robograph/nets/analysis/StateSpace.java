package org.robograph.nets.analysis;

/**
 * The reachability graph, explored breadth-first: markings packed in a paged {@code long[]} arena
 * (state {@code i} at offset {@code (i mod PAGE) * words} of page {@code i / PAGE}), an open-addressing hash
 * set of state indexes, a parent pointer and parent transition per state (shortest firing sequences), and
 * successor lists in compressed-row form (states are expanded in index order, so their edges are
 * contiguous). No object per state, and growth adds pages instead of copying. Bounded by {@link Limits}:
 * when a bound is hit the graph holds the states found so far and {@link #complete()} is false.
 */
final class StateSpace {
    private static final int NONE = -1;
    private static final int PAGE_BITS = 16;
    private static final int PAGE = 1 << PAGE_BITS;
    private static final int PAGE_MASK = PAGE - 1;
    private static final int EDGE_PAGE_BITS = 18;
    private static final int EDGE_PAGE = 1 << EDGE_PAGE_BITS;
    private static final int EDGE_PAGE_MASK = EDGE_PAGE - 1;
    private static final long MAX_EDGES = Integer.MAX_VALUE - 1;

    private final Semantics semantics;
    private final int words;
    private final long memoryBudget;
    private final long maxStates;

    private long[][] arena = new long[16][];
    private int[][] parent = new int[16][];
    private int[][] parentTransition = new int[16][];
    private int[][] edgeStart = new int[16][];
    private int statePages;
    // entry: hash in the high 32 bits, state index + 1 in the low 32 (0 = empty): a probe rarely touches the arena
    private long[] table;
    private int tableMask;
    private int count;

    private int[][] edgeTarget = new int[16][];
    private int[][] edgeTransition = new int[16][];
    private int edgePages;
    private long edgeCount;

    private long bytes;
    private int expanded;
    private boolean complete;
    private String stopReason = "";
    private int overflowState = NONE;
    private long nanos;
    private long cpuNanos;

    private StateSpace(Semantics semantics, Limits limits) {
        this.semantics = semantics;
        this.words = semantics.words();
        this.maxStates = Math.min(limits.maxStates(), Integer.MAX_VALUE - 1);
        this.memoryBudget = Math.min(limits.maxMemory(), available(limits.maxMemory()));
    }

    /** Heap the JVM can still give, with a margin for the analysis passes; collects garbage first if that matters. */
    private static long available(long wanted) {
        Runtime rt = Runtime.getRuntime();
        long free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        if (free * 0.8 < wanted) {
            System.gc();
            free = rt.maxMemory() - (rt.totalMemory() - rt.freeMemory());
        }
        return (long) (free * 0.8);
    }

    static StateSpace explore(Semantics semantics, Limits limits) {
        StateSpace s = new StateSpace(semantics, limits);
        long start = System.nanoTime();
        long cpuStart = threadCpuNanos();
        try {
            s.run();
        } catch (OutOfMemoryError e) {
            // a last resort: the budget normally stops us first; what was stored is still consistent
            s.complete = false;
            s.stopReason = "the JVM ran out of memory (raise -Xmx or lower --max-memory)";
            s.edgeCount = s.expanded == 0 ? 0 : s.edgeBegin(s.expanded);
        }
        s.nanos = System.nanoTime() - start;
        s.cpuNanos = cpuStart < 0 ? s.nanos : threadCpuNanos() - cpuStart;
        return s;
    }

    private static long threadCpuNanos() {
        var bean = java.lang.management.ManagementFactory.getThreadMXBean();
        return bean.isCurrentThreadCpuTimeSupported() ? bean.getCurrentThreadCpuTime() : -1;
    }

    private void run() {
        table = new long[1024];
        tableMask = table.length - 1;
        bytes = table.length * 8L;
        if (!addStatePage() || !addEdgePage()) {
            stop(0, "max-memory is too small for one page of states");
            return;
        }
        long[] cur = new long[words];
        long[] next = new long[words];
        long[] mask = new long[semantics.transitionWords()];
        semantics.initial(cur);
        insert(cur, NONE, NONE, hash(cur, words));
        long e = 0;
        for (int s = 0; s < count; s++) {
            marking(s, cur);
            setEdgeStart(s, e);
            semantics.candidates(cur, mask);
            for (int mw = 0; mw < mask.length; mw++) {
                long bits = mask[mw];
                while (bits != 0) {
                    int t = (mw << 6) + Long.numberOfTrailingZeros(bits);
                    bits &= bits - 1;
                    if (!semantics.isEnabled(cur, t)) {
                        continue;
                    }
                    System.arraycopy(cur, 0, next, 0, words);
                    if (!semantics.fire(next, t)) {
                        overflowState = s;
                        stop(s, "a token count exceeds the counter width (a place may be unbounded)");
                        return;
                    }
                    int h = hash(next, words);
                    int target = lookup(next, h);
                    if (target == NONE) {
                        if (count >= maxStates) {
                            stop(s, "max-states (" + maxStates + ") reached");
                            return;
                        }
                        if (!ensureStateCapacity()) {
                            stop(s, "max-memory reached after " + count + " states");
                            return;
                        }
                        target = insert(next, s, t, h);
                    }
                    if (e >= (long) edgePages << EDGE_PAGE_BITS && (e >= MAX_EDGES || !addEdgePage())) {
                        stop(s, "max-memory reached after " + count + " states (edges)");
                        return;
                    }
                    edgeTarget[(int) (e >>> EDGE_PAGE_BITS)][(int) (e & EDGE_PAGE_MASK)] = target;
                    edgeTransition[(int) (e >>> EDGE_PAGE_BITS)][(int) (e & EDGE_PAGE_MASK)] = t;
                    e++;
                }
            }
            if (s + 1 >= (long) statePages << PAGE_BITS && !addStatePage()) {
                stop(s, "max-memory reached after " + count + " states");
                return;
            }
            setEdgeStart(s + 1, e);
            edgeCount = e;
            expanded = s + 1;
        }
        complete = true;
    }

    private void stop(int state, String reason) {
        complete = false;
        stopReason = reason;
        expanded = state;
        edgeCount = state == 0 ? 0 : edgeBegin(state);
    }

    private void setEdgeStart(int s, long e) {
        edgeStart[s >>> PAGE_BITS][s & PAGE_MASK] = (int) e;
    }

    private boolean fits(long extra) {
        return bytes + extra <= memoryBudget;
    }

    private boolean addStatePage() {
        long pageBytes = (long) PAGE * (8L * words + 12);
        if (!fits(pageBytes)) {
            return false;
        }
        if (statePages == arena.length) {
            int n = arena.length * 2;
            arena = java.util.Arrays.copyOf(arena, n);
            parent = java.util.Arrays.copyOf(parent, n);
            parentTransition = java.util.Arrays.copyOf(parentTransition, n);
            edgeStart = java.util.Arrays.copyOf(edgeStart, n);
        }
        arena[statePages] = new long[PAGE * words];
        parent[statePages] = new int[PAGE];
        parentTransition[statePages] = new int[PAGE];
        edgeStart[statePages] = new int[PAGE];
        statePages++;
        bytes += pageBytes;
        return true;
    }

    private boolean addEdgePage() {
        long pageBytes = EDGE_PAGE * 8L;
        if (!fits(pageBytes)) {
            return false;
        }
        if (edgePages == edgeTarget.length) {
            edgeTarget = java.util.Arrays.copyOf(edgeTarget, edgePages * 2);
            edgeTransition = java.util.Arrays.copyOf(edgeTransition, edgePages * 2);
        }
        edgeTarget[edgePages] = new int[EDGE_PAGE];
        edgeTransition[edgePages] = new int[EDGE_PAGE];
        edgePages++;
        bytes += pageBytes;
        return true;
    }

    private boolean ensureStateCapacity() {
        if (count >= (long) statePages << PAGE_BITS && !addStatePage()) {
            return false;
        }
        // load factor at most 0.7; growing needs the old and the new table at once
        if ((long) count * 10 >= (long) table.length * 7) {
            if (table.length >= 1 << 30 || !fits(table.length * 16L)) {
                return false;
            }
            rehash(table.length * 2);
        }
        return true;
    }

    private void rehash(int size) {
        long[] old = table;
        table = new long[size];
        tableMask = size - 1;
        bytes += (long) (size - old.length) * 8;
        for (long entry : old) {
            if (entry != 0) {
                int slot = (int) (entry >>> 32) & tableMask;
                while (table[slot] != 0) {
                    slot = (slot + 1) & tableMask;
                }
                table[slot] = entry;
            }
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

    private int lookup(long[] m, int h) {
        int slot = h & tableMask;
        while (true) {
            long entry = table[slot];
            if (entry == 0) {
                return NONE;
            }
            if ((int) (entry >>> 32) == h) {
                int idx = (int) entry - 1;
                if (equalsAt(idx, m)) {
                    return idx;
                }
            }
            slot = (slot + 1) & tableMask;
        }
    }

    private boolean equalsAt(int idx, long[] m) {
        long[] page = arena[idx >>> PAGE_BITS];
        int base = (idx & PAGE_MASK) * words;
        for (int w = 0; w < words; w++) {
            if (page[base + w] != m[w]) {
                return false;
            }
        }
        return true;
    }

    private int insert(long[] m, int from, int transition, int h) {
        int idx = count++;
        int page = idx >>> PAGE_BITS;
        int off = idx & PAGE_MASK;
        System.arraycopy(m, 0, arena[page], off * words, words);
        parent[page][off] = from;
        parentTransition[page][off] = transition;
        int slot = h & tableMask;
        while (table[slot] != 0) {
            slot = (slot + 1) & tableMask;
        }
        table[slot] = ((long) h << 32) | (idx + 1L);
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

    /** CPU time of the exploring thread (wall time where the JVM cannot measure it). */
    long cpuNanos() {
        return cpuNanos;
    }

    long memoryBytes() {
        return bytes;
    }

    /** The state whose successor overflowed a P/T counter, or -1. */
    int overflowState() {
        return overflowState;
    }

    void marking(int state, long[] out) {
        System.arraycopy(arena[state >>> PAGE_BITS], (state & PAGE_MASK) * words, out, 0, words);
    }

    int edgeBegin(int state) {
        return edgeStart[state >>> PAGE_BITS][state & PAGE_MASK];
    }

    int edgeEnd(int state) {
        return edgeBegin(state + 1);
    }

    int edgeTarget(int edge) {
        return edgeTarget[edge >>> EDGE_PAGE_BITS][edge & EDGE_PAGE_MASK];
    }

    int edgeTransition(int edge) {
        return edgeTransition[edge >>> EDGE_PAGE_BITS][edge & EDGE_PAGE_MASK];
    }

    private int parentOf(int s) {
        return parent[s >>> PAGE_BITS][s & PAGE_MASK];
    }

    /** The shortest firing sequence (transition indexes) from the initial marking to {@code state}. */
    int[] pathTo(int state) {
        int n = 0;
        for (int s = state; parentOf(s) != NONE; s = parentOf(s)) {
            n++;
        }
        int[] path = new int[n];
        for (int s = state; parentOf(s) != NONE; s = parentOf(s)) {
            path[--n] = parentTransition[s >>> PAGE_BITS][s & PAGE_MASK];
        }
        return path;
    }

    /** Bytes still available under the budget, for the component pass. */
    long remainingBudget() {
        return memoryBudget - bytes;
    }
}
