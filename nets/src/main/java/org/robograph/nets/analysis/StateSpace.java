package org.robograph.nets.analysis;

import java.util.function.BooleanSupplier;

/**
 * The reachability graph, explored breadth-first. An open-addressing hash table (linear probing) holds each
 * state's marking words <em>inline</em> with its hash and number, so a probe reads the table and never the
 * arena. States are expanded in blocks: the successors of up to {@value #BLOCK} states are generated into one
 * reusable buffer, repeats within the block are found in a small local table, and the home slots of the
 * others are touched in one tight loop before any is looked up, so their cache and TLB misses overlap.
 * States are numbered in discovery order; a paged {@code long[]} arena gives the marking of state {@code i}
 * (at offset {@code (i mod P) * words} of page {@code i / P}, pages of at most 256 KiB), read sequentially as the queue
 * advances: the BFS queue is the numbering itself. Per state a parent pointer and parent transition
 * ({@code int} arrays; shortest firing sequences); successor lists in compressed-row form. No object per
 * state; growth adds pages instead of copying. Bounded by {@link Limits} and a cancel test: when one stops it
 * the graph holds the states found so far and {@link #complete()} is false.
 */
final class StateSpace {
    /** Stop reason of a cancelled exploration. */
    static final String CANCELLED = "cancelled";
    /** States expanded between two looks at the cancel test and the thread's interrupt flag. */
    static final int CANCEL_CHECK_INTERVAL = 4096;

    private static final int NONE = -1;
    // pages of at most 256 KiB: below half of G1's smallest region, so not "humongous" objects, each of which
    // would take whole regions (a 1 MiB array plus its header takes two 1 MiB regions, or a 2 MiB one)
    private static final int PAGE_BYTES_BITS = 18;
    private static final int EDGE_PAGE_BITS = PAGE_BYTES_BITS - 2;
    private static final int EDGE_PAGE = 1 << EDGE_PAGE_BITS;
    private static final int EDGE_PAGE_MASK = EDGE_PAGE - 1;
    private static final long MAX_EDGES = Integer.MAX_VALUE - 1;
    private static final int MIN_SLOTS = 1024;
    /** Most states expanded together (their successors generated, then hashed and looked up as a batch). */
    private static final int BLOCK = 256;
    /** Successors a block's buffer holds (more when one state can have more). */
    private static final int BLOCK_SUCCESSORS = 16384;

    private final Semantics semantics;
    private final int words;
    // states per page of the arena and the per-state arrays: 2^pageBits, at most 256 KiB of arena
    private final int pageBits;
    private final int pageSize;
    private final int pageMask;
    private final long memoryBudget;
    private final long maxStates;
    private final BooleanSupplier cancel;

    private long[][] arena = new long[16][];
    private int[][] parent = new int[16][];
    private int[][] parentTransition = new int[16][];
    private int[][] edgeStart = new int[16][];
    private int statePages;
    // slot i at table[i * stride]: (hash << 32 | state index + 1), 0 when empty, then the marking's words
    private final int stride;
    private long[] table;
    private int slotMask;
    private int count;

    private int[][] edgeTarget = new int[16][];
    private int[][] edgeTransition = new int[16][];
    private int edgePages;
    private long edgeCount;

    private long bytes;
    private long peakBytes;
    private int expanded;
    private boolean complete;
    private String stopReason = "";
    private int overflowState = NONE;
    private long nanos;
    private long cpuNanos;
    // what the slot touches read; kept so that the JIT cannot drop those loads
    private long touched;

    private StateSpace(Semantics semantics, Limits limits, BooleanSupplier cancel) {
        this.semantics = semantics;
        this.words = semantics.words();
        this.stride = words + 1;
        this.pageBits = Math.max(4, PAGE_BYTES_BITS - 3 - (32 - Integer.numberOfLeadingZeros(Math.max(1, words) - 1)));
        this.pageSize = 1 << pageBits;
        this.pageMask = pageSize - 1;
        this.maxStates = Math.min(limits.maxStates(), Integer.MAX_VALUE - 1);
        this.memoryBudget = Math.min(limits.maxMemory(), available(limits.maxMemory()));
        this.cancel = cancel;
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
        return explore(semantics, limits, () -> false);
    }

    /**
     * Explores until done, a limit is reached, or {@code cancel} answers true or the thread is interrupted
     * (both looked at every {@link #CANCEL_CHECK_INTERVAL} states; the interrupt flag is left set). A
     * cancelled graph is incomplete with stop reason {@link #CANCELLED}.
     */
    static StateSpace explore(Semantics semantics, Limits limits, BooleanSupplier cancel) {
        StateSpace s = new StateSpace(semantics, limits, cancel);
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
        // the hash table is only for finding states; the passes after exploration get its memory
        s.peakBytes = s.bytes;
        if (s.table != null) {
            s.bytes -= s.table.length * 8L;
            s.table = null;
        }
        return s;
    }

    private static long threadCpuNanos() {
        var bean = java.lang.management.ManagementFactory.getThreadMXBean();
        return bean.isCurrentThreadCpuTimeSupported() ? bean.getCurrentThreadCpuTime() : -1;
    }

    private boolean cancelled() {
        return Thread.currentThread().isInterrupted() || cancel.getAsBoolean();
    }

    private void run() {
        int tc = semantics.transitionCount();
        long tableBytes = ((long) MIN_SLOTS * stride) * 8;
        if (!fits(tableBytes)) {
            stop(0, "max-memory is too small for the hash table");
            return;
        }
        table = new long[MIN_SLOTS * stride];
        slotMask = MIN_SLOTS - 1;
        bytes = tableBytes;
        // one block's successors: room for BLOCK states of a typical net, and always for one state's worst case
        long worst = (long) Math.max(1, tc);
        long capacity = Math.max(worst, BLOCK_SUCCESSORS);
        // per successor: its words, transition, hash, first occurrence, target, index if unique, and up to
        // four local-table ints
        long bufferBytes = capacity * (8L * words + 36) + (BLOCK + 1) * 4L;
        if (!fits(bufferBytes) || capacity * words > Integer.MAX_VALUE - 8) {
            stop(0, "max-memory is too small for the successor buffer");
            return;
        }
        bytes += bufferBytes;
        if (!addStatePage() || !addEdgePage()) {
            stop(0, "max-memory is too small for one page of states");
            return;
        }
        long[] succ = new long[(int) (capacity * words)];
        int[] succT = new int[(int) capacity];
        int[] succH = new int[(int) capacity];
        // within a block, successors met before (siblings share many): the first occurrence, and its state
        int[] firstSeen = new int[(int) capacity];
        int[] succTarget = new int[(int) capacity];
        int[] uniqueAt = new int[(int) capacity];
        int[] local = new int[Integer.highestOneBit((int) capacity * 2 - 1) * 2];
        int[] first = new int[BLOCK + 1];
        long[] cur = new long[words];
        semantics.initial(cur);
        int h0 = hash(cur, 0, words);
        insert(cur, 0, NONE, NONE, h0, freeSlot(h0));
        long e = 0;
        long sink = 0;
        int nextCheck = CANCEL_CHECK_INTERVAL;
        for (int s = 0; s < count; ) {
            if (s >= nextCheck) {
                nextCheck += CANCEL_CHECK_INTERVAL;
                if (cancelled()) {
                    stop(s, CANCELLED);
                    return;
                }
            }
            // 1. the successors of a block of discovered states, into one buffer
            int n = 0;
            int used = 0;
            int overflow = -1;
            while (n < BLOCK && s + n < count && capacity - used >= worst) {
                marking(s + n, cur);
                int k = semantics.successors(cur, succ, succT, used);
                if (k < 0) {
                    overflow = s + n;
                    break;
                }
                first[n++] = used;
                used += k;
            }
            first[n] = used;
            // 2. hash them and find repeats within the block in a small local table (siblings share many
            // successors); then touch the home slots of the others in the big table in a loop without
            // branches, so that their cache and TLB misses overlap instead of coming one after the other
            int localMask = Integer.highestOneBit(Math.max(1, used) * 2 - 1) * 2 - 1;
            int unique = 0;
            for (int i = 0; i < used; i++) {
                int h = hash(succ, i * words, words);
                succH[i] = h;
                int ls = (h ^ (h >>> 16)) & localMask;
                while (true) {
                    int j = local[ls] - 1;
                    if (j < 0) {
                        local[ls] = i + 1;
                        firstSeen[i] = i;
                        uniqueAt[unique++] = i;
                        break;
                    }
                    if (succH[j] == h && sameSuccessor(succ, i, j)) {
                        firstSeen[i] = j;
                        break;
                    }
                    ls = (ls + 1) & localMask;
                }
            }
            java.util.Arrays.fill(local, 0, localMask + 1, 0);
            int mask = slotMask;
            long[] tab = table;
            int last = tab.length - 1;
            for (int q = 0; q < unique; q++) {
                int at = (succH[uniqueAt[q]] & mask) * stride;
                // the home slot's line and the next one: a slot may straddle two, and probing goes on
                sink += tab[at] + tab[Math.min(at + 8, last)];
            }
            // 3. look each one up (now in cache) and insert the new ones, in order: numbering is BFS order
            for (int j = 0; j < n; j++, s++) {
                setEdgeStart(s, e);
                int from = first[j];
                int to = first[j + 1];
                if (!ensureEdgeCapacity(e + (to - from))) {
                    stop(s, "max-memory reached after " + count + " states (edges)");
                    return;
                }
                for (int i = from; i < to; i++) {
                    int off = i * words;
                    int h = succH[i];
                    int target;
                    int seen = firstSeen[i];
                    int slot = seen == i ? probe(succ, off, h) : 0;
                    if (seen != i) {
                        target = succTarget[seen];
                    } else if (slot >= 0) {
                        target = (int) table[slot * stride] - 1;
                    } else {
                        if (count >= maxStates) {
                            stop(s, "max-states (" + maxStates + ") reached");
                            return;
                        }
                        int probed = slotMask;
                        if (!ensureStateCapacity()) {
                            stop(s, "max-memory reached after " + count + " states");
                            return;
                        }
                        int free = slotMask == probed ? -1 - slot : freeSlot(h);
                        target = insert(succ, off, s, succT[i], h, free);
                    }
                    succTarget[i] = target;
                    int page = (int) (e >>> EDGE_PAGE_BITS);
                    int at = (int) (e & EDGE_PAGE_MASK);
                    edgeTarget[page][at] = target;
                    edgeTransition[page][at] = succT[i];
                    e++;
                }
                if (s + 1 >= (long) statePages << pageBits && !addStatePage()) {
                    stop(s, "max-memory reached after " + count + " states");
                    return;
                }
                setEdgeStart(s + 1, e);
                edgeCount = e;
                expanded = s + 1;
            }
            if (overflow >= 0) {
                setEdgeStart(s, e);
                overflowState = overflow;
                stop(overflow, "a token count exceeds the counter width (a place may be unbounded)");
                return;
            }
        }
        touched = sink;
        complete = true;
    }

    private void stop(int state, String reason) {
        complete = false;
        stopReason = reason;
        expanded = state;
        edgeCount = state == 0 ? 0 : edgeBegin(state);
    }

    private void setEdgeStart(int s, long e) {
        edgeStart[s >>> pageBits][s & pageMask] = (int) e;
    }

    private boolean fits(long extra) {
        return bytes + extra <= memoryBudget;
    }

    private boolean addStatePage() {
        long pageBytes = (long) pageSize * (8L * words + 12);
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
        arena[statePages] = new long[pageSize * words];
        parent[statePages] = new int[pageSize];
        parentTransition[statePages] = new int[pageSize];
        edgeStart[statePages] = new int[pageSize];
        statePages++;
        bytes += pageBytes;
        return true;
    }

    private boolean ensureEdgeCapacity(long edges) {
        while (edges > (long) edgePages << EDGE_PAGE_BITS) {
            if (edges > MAX_EDGES || !addEdgePage()) {
                return false;
            }
        }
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
        if (count >= (long) statePages << pageBits && !addStatePage()) {
            return false;
        }
        // load factor at most 0.7; growing needs the old and the new table at once
        long slots = (long) slotMask + 1;
        if ((long) count * 10 >= slots * 7) {
            long newBytes = (slots * 2 * stride) * 8;
            if (slots * 2 * stride > Integer.MAX_VALUE - 8 || !fits(newBytes)) {
                return false;
            }
            rehash((int) (slots * 2));
        }
        return true;
    }

    private void rehash(int slots) {
        long[] old = table;
        long[] next = new long[slots * stride];
        int mask = slots - 1;
        for (int from = 0; from < old.length; from += stride) {
            long entry = old[from];
            if (entry != 0) {
                int slot = (int) (entry >>> 32) & mask;
                while (next[slot * stride] != 0) {
                    slot = (slot + 1) & mask;
                }
                System.arraycopy(old, from, next, slot * stride, words + 1);
            }
        }
        bytes += (long) (next.length - old.length) * 8;
        table = next;
        slotMask = mask;
    }

    private boolean sameSuccessor(long[] succ, int i, int j) {
        int a = i * words;
        int b = j * words;
        for (int w = 0; w < words; w++) {
            if (succ[a + w] != succ[b + w]) {
                return false;
            }
        }
        return true;
    }

    private static int hash(long[] m, int off, int words) {
        long h = 0x9E3779B97F4A7C15L;
        for (int w = 0; w < words; w++) {
            h = (h ^ m[off + w]) * 0xBF58476D1CE4E5B9L;
            h ^= h >>> 31;
        }
        return (int) (h ^ (h >>> 32));
    }

    /** The slot holding the marking {@code m[off .. off + words)}, or {@code -1 - s} for the empty slot s ending the search. */
    private int probe(long[] m, int off, int h) {
        final long[] t = table;
        final int stride = this.stride;
        final int words = this.words;
        int slot = h & slotMask;
        while (true) {
            int base = slot * stride;
            long entry = t[base];
            if (entry == 0) {
                return -1 - slot;
            }
            if ((int) (entry >>> 32) == h) {
                boolean same = true;
                for (int w = 0; w < words; w++) {
                    if (t[base + 1 + w] != m[off + w]) {
                        same = false;
                        break;
                    }
                }
                if (same) {
                    return slot;
                }
            }
            slot = (slot + 1) & slotMask;
        }
    }

    private int freeSlot(int h) {
        int slot = h & slotMask;
        while (table[slot * stride] != 0) {
            slot = (slot + 1) & slotMask;
        }
        return slot;
    }

    private int insert(long[] m, int off, int from, int transition, int h, int slot) {
        int idx = count++;
        int page = idx >>> pageBits;
        int at = idx & pageMask;
        System.arraycopy(m, off, arena[page], at * words, words);
        parent[page][at] = from;
        parentTransition[page][at] = transition;
        int base = slot * stride;
        table[base] = ((long) h << 32) | (idx + 1L);
        System.arraycopy(m, off, table, base + 1, words);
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

    /** Most bytes the exploration held (the hash table included, which is released once it ends). */
    long memoryBytes() {
        return peakBytes;
    }

    /** The state whose successor overflowed a P/T counter, or -1. */
    int overflowState() {
        return overflowState;
    }

    void marking(int state, long[] out) {
        System.arraycopy(arena[state >>> pageBits], (state & pageMask) * words, out, 0, words);
    }

    int edgeBegin(int state) {
        return edgeStart[state >>> pageBits][state & pageMask];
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
        return parent[s >>> pageBits][s & pageMask];
    }

    /** The shortest firing sequence (transition indexes) from the initial marking to {@code state}. */
    int[] pathTo(int state) {
        int n = 0;
        for (int s = state; parentOf(s) != NONE; s = parentOf(s)) {
            n++;
        }
        int[] path = new int[n];
        for (int s = state; parentOf(s) != NONE; s = parentOf(s)) {
            path[--n] = parentTransition[s >>> pageBits][s & pageMask];
        }
        return path;
    }

    /** Bytes still available under the budget, for the component pass. */
    long remainingBudget() {
        return memoryBudget - bytes;
    }
}
