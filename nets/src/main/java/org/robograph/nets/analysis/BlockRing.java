package org.robograph.nets.analysis;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicIntegerArray;
import java.util.concurrent.locks.LockSupport;

/**
 * Hands the breadth-first queue out in blocks of consecutive states and gets their successors back in order.
 * The explorer (the thread that numbers states) takes blocks with {@link #next}; helper threads, when there
 * are any, claim the blocks after it and prepare them ({@link SuccessorBlock#prepare}: generate, hash, look
 * up) while the explorer commits earlier ones. Blocks are claimed and committed in queue order and the
 * explorer alone adds states, so the graph (numbering, parents, edge order) is the same with any number of
 * threads: helpers only save the explorer work. A block the helpers have not claimed yet the explorer
 * prepares itself, so the ring works without helpers too.
 * <p>
 * The ring's size bounds how far helpers run ahead: the further ahead, the more of their look-ups miss
 * states the explorer added meanwhile, which it must then look up again.
 */
final class BlockRing {
    private static final int FREE = 0;
    private static final int CLAIMED = 1;
    private static final int READY = 2;
    /** Spins on a block being prepared before yielding the processor. */
    private static final int SPINS = 1 << 10;

    private final StateSpace space;
    private final Semantics semantics;
    private final SuccessorBlock[] blocks;
    private final AtomicIntegerArray status;
    private final int maxStatesPerBlock;

    private final Object claims = new Object();
    // guarded by claims: the next block to hand out and its first state
    private long nextBlock;
    private int nextState;

    private long committing;
    private volatile int published;
    private volatile int statesPerBlock = 1;
    private volatile boolean closed;
    private volatile Throwable failure;
    private final List<Helper> helpers = new ArrayList<>();

    /**
     * @param worst      most successors one state can have
     * @param blocks     blocks in the ring, each with room for at least {@code worst} successors
     */
    BlockRing(StateSpace space, Semantics semantics, int worst, List<SuccessorBlock> blocks, int maxStatesPerBlock) {
        this.space = space;
        this.semantics = semantics;
        this.blocks = blocks.toArray(SuccessorBlock[]::new);
        this.status = new AtomicIntegerArray(this.blocks.length);
        this.maxStatesPerBlock = Math.max(1, Math.min(maxStatesPerBlock, this.blocks[0].capacity() / Math.max(1, worst)));
    }

    /**
     * Ring size for {@code threads} exploring threads: room for each helper to run a few blocks ahead while
     * the explorer commits (with two per thread a helper sat idle for up to a fifth of the run).
     */
    static int size(int threads) {
        return threads == 1 ? 2 : 4 * threads;
    }

    /** Starts {@code n} helper threads, each with its own copy of the semantics. */
    void startHelpers(int n, Semantics prototype) {
        for (int i = 0; i < n; i++) {
            Helper h = new Helper(prototype.forThread());
            Thread t = new Thread(h, "robograph-explorer-" + (helpers.size() + 1));
            t.setDaemon(true);
            h.thread = t;
            helpers.add(h);
            t.start();
        }
    }

    boolean hasHelpers() {
        return !helpers.isEmpty();
    }

    int helperCount() {
        return helpers.size();
    }

    /** Makes states {@code 0 .. count - 1} available for expansion; {@code perBlock} sizes the next claims. */
    void publish(int count, int perBlock) {
        statesPerBlock = Math.max(1, Math.min(perBlock, maxStatesPerBlock));
        published = count;
        wakeHelpers();
    }

    /**
     * The next block in queue order, prepared (by a helper, or now by the caller); empty when every published
     * state has been handed out and committed: exploration is done.
     */
    java.util.Optional<SuccessorBlock> next() {
        int slot = (int) (committing % blocks.length);
        int spins = 0;
        while (true) {
            int st = status.get(slot);
            if (st == READY) {
                return java.util.Optional.of(blocks[slot]);
            }
            if (st == FREE && nothingLeft(slot)) {
                return java.util.Optional.empty();
            }
            rethrowFailure();
            // our block unclaimed: this prepares it; a helper preparing it: this prepares a later one meanwhile
            if (prepareNext(semantics)) {
                spins = 0;
            } else if (++spins < SPINS) {
                Thread.onSpinWait();
            } else {
                spins = 0;
                Thread.yield();
            }
        }
    }

    /**
     * The block {@link #next} returned is committed (its buffers may be reused) and states
     * {@code 0 .. count - 1} are numbered: one wake-up of the helpers for both.
     */
    void committed(int count, int perBlock) {
        int slot = (int) (committing % blocks.length);
        committing++;
        status.set(slot, FREE);
        publish(count, perBlock);
    }

    /** Whether the block in {@code slot}, which the explorer waits for, will never come: nothing left to expand. */
    private boolean nothingLeft(int slot) {
        synchronized (claims) {
            return status.get(slot) == FREE && published <= nextState;
        }
    }

    /**
     * Claims the next block in queue order and prepares it, when its slot is free and there are states for
     * it; false when there is nothing to claim now.
     */
    private boolean prepareNext(Semantics with) {
        int slot;
        int from;
        int to;
        synchronized (claims) {
            slot = (int) (nextBlock % blocks.length);
            int available = published - nextState;
            if (status.get(slot) != FREE || available <= 0) {
                return false;
            }
            from = nextState;
            to = from + Math.min(available, statesPerBlock);
            nextState = to;
            nextBlock++;
            status.set(slot, CLAIMED);
        }
        blocks[slot].prepare(with, space, space.table(), from, to);
        status.set(slot, READY);
        return true;
    }

    private void rethrowFailure() {
        Throwable t = failure;
        if (t instanceof Error e) {
            throw e;
        }
        if (t != null) {
            throw new IllegalStateException("an exploring thread failed: " + t, t);
        }
    }

    private void wakeHelpers() {
        for (Helper h : helpers) {
            if (h.parked) {
                LockSupport.unpark(h.thread);
            }
        }
    }

    /** Stops and joins the helpers (a helper finishes the block in hand first). */
    void close() {
        closed = true;
        boolean interrupted = false;
        for (Helper h : helpers) {
            LockSupport.unpark(h.thread);
            while (h.thread.isAlive()) {
                try {
                    h.thread.join();
                } catch (InterruptedException e) {
                    interrupted = true;
                }
            }
        }
        if (interrupted) {
            Thread.currentThread().interrupt();
        }
    }

    /** CPU time the helpers used (valid after {@link #close}). */
    long helperCpuNanos() {
        long sum = 0;
        for (Helper h : helpers) {
            sum += h.cpuNanos;
        }
        return sum;
    }

    private final class Helper implements Runnable {
        private final Semantics semantics;
        private Thread thread;
        private volatile boolean parked;
        private long cpuNanos;

        Helper(Semantics semantics) {
            this.semantics = semantics;
        }

        @Override
        public void run() {
            long cpuStart = StateSpace.threadCpuNanos();
            try {
                while (!closed) {
                    if (!prepareNext(semantics)) {
                        waitForWork();
                    }
                }
            } catch (Throwable t) {
                failure = t;
            } finally {
                cpuNanos = StateSpace.threadCpuNanos() - cpuStart;
            }
        }

        private void waitForWork() {
            parked = true;
            // look again after saying so: a publish in between either is seen here or unparks us
            boolean work;
            synchronized (claims) {
                work = status.get((int) (nextBlock % blocks.length)) == FREE && published > nextState;
            }
            if (!work && !closed) {
                LockSupport.park(this);
            }
            parked = false;
        }
    }
}
