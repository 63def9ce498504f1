package org.robograph.sim.world;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.time.ZoneId;
import java.time.ZoneOffset;

/**
 * Simulated time. It moves only through {@link #advance(Duration)}; a paced clock (real time or
 * N times faster) then waits until the wall clock has caught up, a virtual clock does not wait at
 * all. {@link #asClock()} gives a {@link java.time.Clock} view for components that take one
 * (dispatcher timers, heartbeat monitors), so every part of a simulated run follows the same time.
 */
public final class SimClock {

    /** Wall time and waiting, injectable so that pacing is testable without sleeping. */
    public interface Wall {
        long nanoTime();

        void sleepNanos(long nanos) throws InterruptedException;

        Wall SYSTEM = new Wall() {
            @Override
            public long nanoTime() {
                return System.nanoTime();
            }

            @Override
            public void sleepNanos(long nanos) throws InterruptedException {
                Thread.sleep(nanos / 1_000_000, (int) (nanos % 1_000_000));
            }
        };
    }

    private final Instant epoch;
    private final double speed;
    private final Wall wall;
    private final long wallStart;
    private volatile long simNanos;

    private SimClock(Instant epoch, double speed, Wall wall) {
        this.epoch = epoch;
        this.speed = speed;
        this.wall = wall;
        this.wallStart = wall.nanoTime();
    }

    /** As fast as possible: {@link #advance} never waits. */
    public static SimClock virtual(Instant epoch) {
        return new SimClock(epoch, Double.POSITIVE_INFINITY, Wall.SYSTEM);
    }

    public static SimClock realTime(Instant epoch) {
        return paced(epoch, 1, Wall.SYSTEM);
    }

    /** {@code speed} simulated seconds per wall second. */
    public static SimClock faster(Instant epoch, double speed) {
        return paced(epoch, speed, Wall.SYSTEM);
    }

    public static SimClock paced(Instant epoch, double speed, Wall wall) {
        if (!(speed > 0)) {
            throw new IllegalArgumentException("speed must be positive, got " + speed);
        }
        return new SimClock(epoch, speed, wall);
    }

    /** Simulated seconds per wall second; infinite for a virtual clock. */
    public double speed() {
        return speed;
    }

    public boolean isVirtual() {
        return Double.isInfinite(speed);
    }

    public Instant now() {
        return epoch.plusNanos(simNanos);
    }

    public Duration elapsed() {
        return Duration.ofNanos(simNanos);
    }

    /** Moves simulated time on by {@code dt}; a paced clock first waits for the wall clock. */
    public void advance(Duration dt) throws InterruptedException {
        long target = simNanos + dt.toNanos();
        if (!isVirtual()) {
            long wallTarget = wallStart + (long) (target / speed);
            long wait = wallTarget - wall.nanoTime();
            if (wait > 0) {
                wall.sleepNanos(wait);
            }
        }
        simNanos = target;
    }

    /** How far the simulation is behind its pace, zero for a virtual clock or when on time. */
    public Duration lag() {
        if (isVirtual()) {
            return Duration.ZERO;
        }
        long behind = wall.nanoTime() - wallStart - (long) (simNanos / speed);
        return Duration.ofNanos(Math.max(0, behind));
    }

    /** A {@link java.time.Clock} that reads this simulated time. */
    public Clock asClock() {
        return new Clock() {
            @Override
            public ZoneId getZone() {
                return ZoneOffset.UTC;
            }

            @Override
            public Clock withZone(ZoneId zone) {
                return this;
            }

            @Override
            public Instant instant() {
                return now();
            }
        };
    }
}
