package org.robograph.dispatch.engine;

/**
 * Runs a task once, after a delay, on the dispatcher's thread. Real time in production
 * ({@link ExecutorScheduler}), virtual time in tests and the offline runner ({@link VirtualScheduler}).
 */
public interface Scheduler {

    Cancellable schedule(long delayNanos, Runnable task);

    /** A scheduled task that has not run yet; cancelling after it ran does nothing. */
    interface Cancellable {
        void cancel();
    }
}
