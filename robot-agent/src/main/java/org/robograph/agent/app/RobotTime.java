package org.robograph.agent.app;

import java.time.Clock;
import java.time.Duration;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

/**
 * The robot's time: a {@link Clock} and one-shot timers on it. Real time in production
 * ({@link #system()}), simulated time under the simulator ({@link SteppedTime}). Timer tasks must be
 * short: modules hand them to their own executor.
 */
public interface RobotTime {

    Clock clock();

    /** Runs {@code task} once after {@code delay} of this time. */
    Cancellable schedule(Duration delay, Runnable task);

    /** Seconds since the epoch on {@link #clock()}. */
    default double seconds() {
        var i = clock().instant();
        return i.getEpochSecond() + i.getNano() / 1e9;
    }

    /** Runs {@code task} every {@code period} until cancelled. */
    default Cancellable every(Duration period, Runnable task) {
        final class Repeat implements Cancellable {
            private volatile boolean cancelled;
            private volatile Cancellable next;

            void arm() {
                if (!cancelled) {
                    next = schedule(period, () -> {
                        if (!cancelled) {
                            task.run();
                            arm();
                        }
                    });
                }
            }

            @Override
            public void cancel() {
                cancelled = true;
                Cancellable n = next;
                if (n != null) {
                    n.cancel();
                }
            }
        }
        Repeat r = new Repeat();
        r.arm();
        return r;
    }

    /** A pending timer. */
    interface Cancellable {
        void cancel();
    }

    /** Wall-clock time with a daemon timer thread. */
    static RobotTime system() {
        ScheduledExecutorService timers = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "robot-time");
            t.setDaemon(true);
            return t;
        });
        Clock clock = Clock.systemUTC();
        return new RobotTime() {
            @Override
            public Clock clock() {
                return clock;
            }

            @Override
            public Cancellable schedule(Duration delay, Runnable task) {
                var f = timers.schedule(task, Math.max(0, delay.toNanos()), TimeUnit.NANOSECONDS);
                return () -> f.cancel(false);
            }
        };
    }
}
