package org.robograph.agent.app;

import java.util.Queue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.Executor;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.ThreadPoolExecutor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The threads the modules and dispatchers of the agents in one process share: a few workers, and on
 * them one {@link Lane} per module. A lane runs its tasks one at a time, in submission order, each
 * seeing what the previous one did, so a module's state needs no locks, as if it had a thread of its
 * own. A dozen modules per robot, each parked on a thread of its own, cost a context switch per message
 * and hundreds of threads for a fleet in one process; workers that are busy anyway take the next lane's
 * task without sleeping. Tasks must not block for long: they hold a worker every other module may need.
 */
public final class AgentThreads {
    private static final Logger LOG = LoggerFactory.getLogger(AgentThreads.class);
    /** Tasks a lane runs before it lets the other lanes have the worker. */
    private static final int BATCH = 64;
    private static volatile AgentThreads shared;

    private final ExecutorService workers;
    private final int size;

    private AgentThreads(int size, String prefix) {
        this.size = size;
        AtomicInteger n = new AtomicInteger();
        this.workers = new ThreadPoolExecutor(size, size, 0, TimeUnit.MILLISECONDS, new LinkedBlockingQueue<>(), r -> {
            Thread t = new Thread(r, prefix + "-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        });
    }

    /** {@code workers} daemon threads named {@code prefix-N}. */
    public static AgentThreads of(int workers, String prefix) {
        if (workers < 1) {
            throw new IllegalArgumentException("at least one worker, got " + workers);
        }
        return new AgentThreads(workers, prefix);
    }

    /** The process-wide workers: one per core, at least two. */
    public static AgentThreads shared() {
        AgentThreads s = shared;
        if (s == null) {
            synchronized (AgentThreads.class) {
                s = shared;
                if (s == null) {
                    s = of(Math.max(2, Runtime.getRuntime().availableProcessors()), "agent-worker");
                    shared = s;
                }
            }
        }
        return s;
    }

    public int workers() {
        return size;
    }

    /** A new serial lane; {@code name} is for log lines. */
    public Lane lane(String name) {
        return new Lane(name, workers);
    }

    /**
     * A serial executor on the shared workers. After {@link #close()} it drops what it is given
     * (a timer of a closed module firing late is not an error).
     */
    public static final class Lane implements Executor, AutoCloseable {
        private final String name;
        private final Executor workers;
        private final Queue<Runnable> tasks = new ConcurrentLinkedQueue<>();
        private final AtomicBoolean scheduled = new AtomicBoolean();
        private final Runnable drain = this::drain;
        private volatile Thread runner;
        private volatile boolean closed;

        private Lane(String name, Executor workers) {
            this.name = name;
            this.workers = workers;
        }

        @Override
        public void execute(Runnable task) {
            if (closed) {
                return;
            }
            tasks.add(task);
            schedule();
        }

        private void schedule() {
            if (scheduled.compareAndSet(false, true)) {
                workers.execute(drain);
            }
        }

        private void drain() {
            runner = Thread.currentThread();
            try {
                for (int i = 0; i < BATCH; i++) {
                    Runnable r = tasks.poll();
                    if (r == null) {
                        break;
                    }
                    if (closed) {
                        continue;
                    }
                    try {
                        r.run();
                    } catch (RuntimeException | Error e) {
                        LOG.error("{}: task failed: {}", name, e.toString(), e);
                    }
                }
            } finally {
                runner = null;
                scheduled.set(false);
            }
            if (!tasks.isEmpty()) {
                schedule();
            }
        }

        /** Whether the calling thread is running this lane's task. */
        public boolean inLane() {
            return runner == Thread.currentThread();
        }

        public String name() {
            return name;
        }

        /** Later tasks are dropped; queued ones are not run. */
        @Override
        public void close() {
            closed = true;
            tasks.clear();
        }

        @Override
        public String toString() {
            return "lane " + name;
        }
    }
}
