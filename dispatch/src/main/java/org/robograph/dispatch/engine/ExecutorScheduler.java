package org.robograph.dispatch.engine;

import java.util.concurrent.Executor;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;

/** Real time: a timer thread waits, then hands the task to the dispatcher's loop. */
public final class ExecutorScheduler implements Scheduler {
    private final ScheduledExecutorService timers;
    private final Executor loop;

    public ExecutorScheduler(ScheduledExecutorService timers, Executor loop) {
        this.timers = timers;
        this.loop = loop;
    }

    @Override
    public Cancellable schedule(long delayNanos, Runnable task) {
        ScheduledFuture<?> f = timers.schedule(() -> loop.execute(task), Math.max(0, delayNanos), TimeUnit.NANOSECONDS);
        return () -> f.cancel(false);
    }
}
