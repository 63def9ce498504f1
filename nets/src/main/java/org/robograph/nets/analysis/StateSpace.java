package org.robograph.nets.analysis;

import java.util.function.BooleanSupplier;

/**
 * The reachability graph, explored breadth-first. States are numbered in discovery order; a paged
 * {@code long[]} arena gives the marking of state {@code i} (at offset {@code (i mod P) * words} of page
 * {@code i / P}, pages of at most 256 KiB), read sequentially as the queue advances: the BFS queue is the
 * numbering itself. The visited set is a {@link MarkingTable}. The queue is expanded in blocks of consecutive
 * states ({@link SuccessorBlock}: successors generated, hashed and looked up with their cache misses
 * overlapped), handed out by a {@link BlockRing} to helper threads when
 * there are several and numbered here in queue order, so the graph is the same with any number of threads.
 * Per state a parent pointer ({@code int} pages; shortest firing sequences, the transitions found again
 * when one is asked for); successor lists in compressed-row form, transitions as narrow as the net allows
 * ({@link EdgeTransitions}). No object per state; growth adds pages instead of copying.
 * Bounded by {@link Limits} and a cancel test: when one stops it the graph holds the states found so far and
 * {@link #complete()} is false.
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
    /**
     * Successors per block, about: small enough that the table lines a block's look-ups touch stay in the
     * cache until they are used (measured on philosophers and token rings: 128 to 512 best, 16,384 a third slower).
     */
    private static final int BLOCK_TARGET = 256;
    /** Most states in one block. */
    private static final int MAX_BLOCK_STATES = 256;
    /** Successors a block's buffer holds (more when one state can have more): room for a block of the target size. */
    private static final int BLOCK_SUCCESSORS = 16 * BLOCK_TARGET;
    /**
     * States found before helper threads start. Below it one thread is as fast (philosophers 9 and 10,
     * 20,000 and 60,000 states, ran at half speed with a helper from 4,096: the table is still in one
     * processor's cache and the run is over in milliseconds).
     */
    private static final int HELPERS_FROM = 1 << 16;

    private final Semantics semantics;
    private final int words;
    private final int threads;
    private final int helpersFrom;
    // states per page of the arena and the per-state arrays: 2^pageBits, at most 256 KiB of arena
    private final int pageBits;
    private final int pageSize;
    private final int pageMask;
    private final long memoryBudget;
    private final long maxStates;
    private final BooleanSupplier cancel;

    private long[][] arena = new long[16][];
    private int[][] parent = new int[16][];
    private int[][] edgeStart = new int[16][];
    private int statePages;
    // helpers read it while this thread replaces it with a grown one
    private volatile MarkingTable table;
    private int count;

    private int[][] edgeTarget = new int[16][];
    private final EdgeTransitions edgeTransitions;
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
    private long helperCpuNanos;
    private int helpers;
    // what the slot touches read; kept so that the JIT cannot drop those loads
    private long touched;

    private StateSpace(Semantics semantics, Limits limits, BooleanSupplier cancel, int threads, int helpersFrom) {
        this.semantics = semantics;
        this.words = semantics.words();
        this.threads = Math.max(1, threads);
        this.helpersFrom = helpersFrom;
        this.pageBits = Math.max(4, PAGE_BYTES_BITS - 3 - (32 - Integer.numberOfLeadingZeros(Math.max(1, words) - 1)));
        this.pageSize = 1 << pageBits;
        this.pageMask = pageSize - 1;
        this.maxStates = Math.min(limits.maxStates(), Integer.MAX_VALUE - 1);
        this.memoryBudget = Math.min(limits.maxMemory(), available(limits.maxMemory()));
        this.cancel = cancel;
        this.edgeTransitions = new EdgeTransitions(semantics.transitionCount(), EDGE_PAGE_BITS);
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
        return explore(semantics, limits, () -> false, 1);
    }

    /**
     * Explores with {@code threads} threads (this one and helpers; the graph is the same for any number)
     * until done, a limit is reached, or {@code cancel} answers true or the thread is interrupted (both looked
     * at every {@link #CANCEL_CHECK_INTERVAL} states; the interrupt flag is left set). A cancelled graph is
     * incomplete with stop reason {@link #CANCELLED}.
     */
    static StateSpace explore(Semantics semantics, Limits limits, BooleanSupplier cancel, int threads) {
        return explore(semantics, limits, cancel, threads, HELPERS_FROM);
    }

    /** {@link #explore(Semantics, Limits, BooleanSupplier, int)} with helpers from {@code helpersFrom} states on. */
    static StateSpace explore(Semantics semantics, Limits limits, BooleanSupplier cancel, int threads,
                              int helpersFrom) {
        StateSpace s = new StateSpace(semantics, limits, cancel, threads, helpersFrom);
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
        s.cpuNanos = (cpuStart < 0 ? s.nanos : threadCpuNanos() - cpuStart) + s.helperCpuNanos;
        // the hash table is only for finding states; the passes after exploration get its memory
        s.peakBytes = s.bytes;
        if (s.table != null) {
            s.bytes -= s.table.bytes();
            s.table = null;
        }
        return s;
    }

    /** CPU time of the calling thread, or -1 where the JVM cannot measure it. */
    static long threadCpuNanos() {
        var bean = java.lang.management.ManagementFactory.getThreadMXBean();
        return bean.isCurrentThreadCpuTimeSupported() ? bean.getCurrentThreadCpuTime() : -1;
    }

    private boolean cancelled() {
        return Thread.currentThread().isInterrupted() || cancel.getAsBoolean();
    }

    private void run() {
        int tc = semantics.transitionCount();
        long tableBytes = MarkingTable.bytes(MIN_SLOTS, words);
        if (!fits(tableBytes)) {
            stop(0, "max-memory is too small for the hash table");
            return;
        }
        table = new MarkingTable(MIN_SLOTS, words);
        bytes = tableBytes;
        // each block has room for a typical run of states, and always for one state's worst case
        int worst = Math.max(1, tc);
        long capacity = Math.max(worst, BLOCK_SUCCESSORS);
        int ringSize = BlockRing.size(threads);
        long blockBytes = SuccessorBlock.bytes(capacity, MAX_BLOCK_STATES, words) * ringSize;
        if (!fits(blockBytes) || capacity * words > Integer.MAX_VALUE - 8) {
            stop(0, "max-memory is too small for the successor buffers");
            return;
        }
        bytes += blockBytes;
        if (!addStatePage() || !addEdgePage()) {
            stop(0, "max-memory is too small for one page of states");
            return;
        }
        java.util.List<SuccessorBlock> blocks = new java.util.ArrayList<>();
        for (int i = 0; i < ringSize; i++) {
            blocks.add(new SuccessorBlock((int) capacity, MAX_BLOCK_STATES, words));
        }
        long[] initial = new long[words];
        semantics.initial(initial);
        int h0 = MarkingTable.hash(initial, 0, words);
        insert(initial, 0, NONE, h0, table.freeSlot(h0));
        BlockRing ring = new BlockRing(this, semantics, worst, blocks, MAX_BLOCK_STATES);
        try {
            explore(ring);
        } finally {
            ring.close();
            helperCpuNanos = ring.helperCpuNanos();
            helpers = ring.helperCount();
        }
    }

    /** Commits blocks in queue order until every state is expanded or a limit stops it. */
    private void explore(BlockRing ring) {
        long e = 0;
        int nextCheck = CANCEL_CHECK_INTERVAL;
        ring.publish(count, 1);
        while (true) {
            if (expanded >= nextCheck) {
                nextCheck += CANCEL_CHECK_INTERVAL;
                if (cancelled()) {
                    stop(expanded, CANCELLED);
                    return;
                }
            }
            if (!ring.hasHelpers() && threads > 1 && count >= helpersFrom) {
                ring.startHelpers(threads - 1, semantics);
            }
            var next = ring.next();
            if (next.isEmpty()) {
                break;
            }
            SuccessorBlock b = next.get();
            e = commit(b, e);
            if (e < 0) {
                return;
            }
            if (b.overflow() >= 0) {
                setEdgeStart(expanded, e);
                overflowState = b.overflow();
                stop(b.overflow(), "a token count exceeds the counter width (a place may be unbounded)");
                return;
            }
            // from here on a helper may reuse the block; blocks of about BLOCK_TARGET successors: their
            // look-ups stay in the cache between touch and use
            long degree = Math.max(1, e / Math.max(1, expanded));
            ring.committed(count, (int) Math.max(1, BLOCK_TARGET / degree));
        }
        complete = true;
    }

    /**
     * Numbers the block's new successors (looking up again those the preparing thread did not find: an
     * earlier block, or an earlier successor in this one, may have added them since) and records its edges.
     * Returns the edge count after it, or -1 when a limit stopped the exploration.
     */
    private long commit(SuccessorBlock b, long e) {
        final int words = this.words;
        long sink = 0;
        for (int q = 0; q < b.missingCount; q++) {
            sink += table.touch(b.hash[b.missing[q]]);
        }
        touched += sink;
        int s = b.from();
        for (int j = 0; j < b.states(); j++, s++) {
            setEdgeStart(s, e);
            int from = b.first[j];
            int to = b.first[j + 1];
            if (!ensureEdgeCapacity(e + (to - from))) {
                stop(s, "max-memory reached after " + count + " states (edges)");
                return -1;
            }
            for (int i = from; i < to; i++) {
                int target = b.resolved[i];
                if (target < 0) {
                    int off = i * words;
                    int h = b.hash[i];
                    int slot = table.find(b.marking, off, h);
                    if (slot >= 0) {
                        target = table.state(slot);
                    } else {
                        if (count >= maxStates) {
                            stop(s, "max-states (" + maxStates + ") reached");
                            return -1;
                        }
                        MarkingTable before = table;
                        if (!ensureStateCapacity()) {
                            stop(s, "max-memory reached after " + count + " states");
                            return -1;
                        }
                        int free = table == before ? -1 - slot : table.freeSlot(h);
                        target = insert(b.marking, off, s, h, free);
                    }
                }
                int page = (int) (e >>> EDGE_PAGE_BITS);
                int at = (int) (e & EDGE_PAGE_MASK);
                edgeTarget[page][at] = target;
                edgeTransitions.set(e, b.transition[i]);
                e++;
            }
            if (s + 1 >= (long) statePages << pageBits && !addStatePage()) {
                stop(s, "max-memory reached after " + count + " states");
                return -1;
            }
            setEdgeStart(s + 1, e);
            edgeCount = e;
            expanded = s + 1;
        }
        return e;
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
        long pageBytes = (long) pageSize * (8L * words + 8);
        if (!fits(pageBytes)) {
            return false;
        }
        if (statePages == arena.length) {
            int n = arena.length * 2;
            arena = java.util.Arrays.copyOf(arena, n);
            parent = java.util.Arrays.copyOf(parent, n);
            edgeStart = java.util.Arrays.copyOf(edgeStart, n);
        }
        arena[statePages] = new long[pageSize * words];
        parent[statePages] = new int[pageSize];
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
        long pageBytes = EDGE_PAGE * 4L + edgeTransitions.pageBytes();
        if (!fits(pageBytes)) {
            return false;
        }
        if (edgePages == edgeTarget.length) {
            edgeTarget = java.util.Arrays.copyOf(edgeTarget, edgePages * 2);
        }
        edgeTarget[edgePages] = new int[EDGE_PAGE];
        edgeTransitions.addPage();
        edgePages++;
        bytes += pageBytes;
        return true;
    }

    private boolean ensureStateCapacity() {
        if (count >= (long) statePages << pageBits && !addStatePage()) {
            return false;
        }
        // load factor at most 0.7; growing needs the old and the new table at once
        long slots = table.capacity();
        if ((long) count * 10 >= slots * 7) {
            long newBytes = MarkingTable.bytes(slots * 2, words);
            if (slots * 2 * (words + 1) > Integer.MAX_VALUE - 8 || !fits(newBytes)) {
                return false;
            }
            MarkingTable grown = table.grownTo((int) (slots * 2));
            bytes += grown.bytes() - table.bytes();
            table = grown;
        }
        return true;
    }

    private int insert(long[] m, int off, int from, int h, int slot) {
        int idx = count++;
        int page = idx >>> pageBits;
        int at = idx & pageMask;
        System.arraycopy(m, off, arena[page], at * words, words);
        parent[page][at] = from;
        table.put(slot, m, off, h, idx);
        return idx;
    }

    /** The visited set as it is now (helpers read it while the explorer grows it). */
    MarkingTable table() {
        return table;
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

    /** Helper threads that took part (none for a small net: it is done before they would start). */
    int helpers() {
        return helpers;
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
        return edgeTransitions.get(edge);
    }

    private int parentOf(int s) {
        return parent[s >>> pageBits][s & pageMask];
    }

    /**
     * The shortest firing sequence (transition indexes) from the initial marking to {@code state}. Each step is
     * the first transition of the parent's that reaches the child: the one that discovered it, since a
     * state's successors are numbered in transition order (so it need not be stored per state).
     */
    int[] pathTo(int state) {
        int n = 0;
        for (int s = state; parentOf(s) != NONE; s = parentOf(s)) {
            n++;
        }
        int[] path = new int[n];
        long[] from = new long[words];
        long[] to = new long[words];
        for (int s = state; parentOf(s) != NONE; s = parentOf(s)) {
            marking(parentOf(s), from);
            marking(s, to);
            path[--n] = firstTransitionBetween(from, to);
        }
        return path;
    }

    private int firstTransitionBetween(long[] from, long[] to) {
        for (int t = 0; t < semantics.transitionCount(); t++) {
            if (semantics.isEnabled(from, t)) {
                long[] next = from.clone();
                if (semantics.fire(next, t) && java.util.Arrays.equals(next, to)) {
                    return t;
                }
            }
        }
        throw new IllegalStateException("no transition leads from a state to the child it discovered");
    }

    /** Bytes still available under the budget, for the component pass. */
    long remainingBudget() {
        return memoryBudget - bytes;
    }
}
