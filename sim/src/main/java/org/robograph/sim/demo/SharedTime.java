package org.robograph.sim.demo;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import org.robograph.agent.app.RobotTime;
import org.robograph.sim.world.SimClock;

/**
 * The simulated time of {@code demo --processes}: every process of the demo computes it from the same
 * wall-clock instant (simulated zero at {@code startMillis} of {@link System#currentTimeMillis()}, then
 * {@code speed} simulated seconds per wall second from {@code epoch}), so the simulator, the agents and the
 * fleet dispatcher agree on the time without exchanging it. Until {@link #start} it stands still at the
 * epoch and timers wait. The simulator paces its {@link SimClock} on {@link #wall()}; when a loaded
 * machine makes it slip behind, the other processes do not wait for it.
 */
public final class SharedTime implements RobotTime {
    private final double speed;
    private final Instant epoch;
    private final ScheduledExecutorService timers;
    private final List<Timer> pending = new ArrayList<>();
    private volatile long startNanos;
    private volatile boolean started;

    public SharedTime(double speed, Instant epoch) {
        if (speed <= 0) {
            throw new IllegalArgumentException("speed must be positive: " + speed);
        }
        this.speed = speed;
        this.epoch = epoch;
        this.timers = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "shared-time");
            t.setDaemon(true);
            return t;
        });
    }

    /** Fixes simulated zero at {@code startMillis} (wall clock, possibly a little ahead); later calls are ignored. */
    public synchronized void start(long startMillis) {
        if (started) {
            return;
        }
        startNanos = System.nanoTime() + (startMillis - System.currentTimeMillis()) * 1_000_000L;
        started = true;
        pending.forEach(Timer::arm);
        pending.clear();
    }

    public boolean started() {
        return started;
    }

    /** Simulated seconds since zero (0 before the start). */
    public double elapsed() {
        return started ? Math.max(0, (System.nanoTime() - startNanos) / 1e9 * speed) : 0;
    }

    /** Wall nanoseconds since simulated zero (0 before it), for a paced {@link SimClock}. */
    public SimClock.Wall wall() {
        return new SimClock.Wall() {
            @Override
            public long nanoTime() {
                return started ? Math.max(0, System.nanoTime() - startNanos) : 0;
            }

            @Override
            public void sleepNanos(long nanos) throws InterruptedException {
                SimClock.Wall.SYSTEM.sleepNanos(nanos);
            }
        };
    }

    @Override
    public Clock clock() {
        return SimClock.reading(() -> epoch.plusNanos((long) (elapsed() * 1e9)));
    }

    @Override
    public synchronized Cancellable schedule(Duration delay, Runnable task) {
        Timer t = new Timer(delay.toNanos() / 1e9, task);
        if (started) {
            t.arm();
        } else {
            pending.add(t);
        }
        return t;
    }

    /** Stops the timer thread. */
    public void close() {
        timers.shutdownNow();
    }

    private final class Timer implements Cancellable {
        private final double simulatedDelay;
        private final Runnable task;
        private final double from;
        private volatile boolean cancelled;
        private volatile ScheduledFuture<?> future;

        Timer(double simulatedDelay, Runnable task) {
            this.simulatedDelay = Math.max(0, simulatedDelay);
            this.task = task;
            this.from = elapsed();
        }

        void arm() {
            if (cancelled) {
                return;
            }
            long due = startNanos + (long) ((from + simulatedDelay) / speed * 1e9);
            future = timers.schedule(() -> {
                if (!cancelled) {
                    task.run();
                }
            }, Math.max(0, due - System.nanoTime()), TimeUnit.NANOSECONDS);
        }

        @Override
        public void cancel() {
            cancelled = true;
            ScheduledFuture<?> f = future;
            if (f != null) {
                f.cancel(false);
            }
        }
    }
}
