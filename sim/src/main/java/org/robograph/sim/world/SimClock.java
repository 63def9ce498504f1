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
 *
 * <p>A paced clock that falls behind (a step took longer than its share, a GC pause, a busy machine)
 * catches up by not waiting, but never from further back than {@code maxBehind} of simulated time:
 * beyond that its schedule slips ({@link #slipped()}) and the run takes longer. Catching up a whole
 * wall second at 20x would push 20 s of robot time through in a burst, faster than the robots' control
 * loops and the broker can follow, so every pose would be stale and every timeout would fire at once.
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

    /** How far behind its schedule a paced clock may fall before the schedule slips (simulated time). */
    public static final Duration MAX_BEHIND = Duration.ofMillis(250);

    private final Instant epoch;
    private final double speed;
    private final Wall wall;
    private final long maxBehindWall;
    private volatile long wallStart;
    private volatile long slippedNanos;
    private volatile long simNanos;

    private SimClock(Instant epoch, double speed, Wall wall, Duration maxBehind) {
        this.epoch = epoch;
        this.speed = speed;
        this.wall = wall;
        this.wallStart = wall.nanoTime();
        this.maxBehindWall = Double.isInfinite(speed) ? Long.MAX_VALUE
                : (long) Math.min(Long.MAX_VALUE / 2.0, maxBehind.toNanos() / speed);
    }

    /** As fast as possible: {@link #advance} never waits. */
    public static SimClock virtual(Instant epoch) {
        return new SimClock(epoch, Double.POSITIVE_INFINITY, Wall.SYSTEM, Duration.ZERO);
    }

    public static SimClock realTime(Instant epoch) {
        return paced(epoch, 1, Wall.SYSTEM);
    }

    /** {@code speed} simulated seconds per wall second. */
    public static SimClock faster(Instant epoch, double speed) {
        return paced(epoch, speed, Wall.SYSTEM);
    }

    /** {@code speed} simulated seconds per wall second on {@code wall}, at most {@link #MAX_BEHIND} behind. */
    public static SimClock paced(Instant epoch, double speed, Wall wall) {
        return paced(epoch, speed, wall, MAX_BEHIND);
    }

    /** {@code maxBehind}: simulated time the clock may fall behind before its schedule slips. */
    public static SimClock paced(Instant epoch, double speed, Wall wall, Duration maxBehind) {
        if (!(speed > 0)) {
            throw new IllegalArgumentException("speed must be positive, got " + speed);
        }
        if (maxBehind.isNegative()) {
            throw new IllegalArgumentException("maxBehind must not be negative, got " + maxBehind);
        }
        return new SimClock(epoch, speed, wall, maxBehind);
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

    /**
     * Moves simulated time on by {@code dt}; a paced clock first waits for the wall clock. Returns how
     * late this step is, in wall nanoseconds: how long after its due wall time the clock got there (0 when
     * on time, and always 0 for a virtual clock). A step more than the maximum behind is late slips the
     * schedule by the excess.
     */
    public long advance(Duration dt) throws InterruptedException {
        long target = simNanos + dt.toNanos();
        long late = 0;
        if (!isVirtual()) {
            long wallTarget = wallStart + (long) (target / speed);
            long wait = wallTarget - wall.nanoTime();
            if (wait > 0) {
                wall.sleepNanos(wait);
                wait = wallTarget - wall.nanoTime();
            }
            late = Math.max(0, -wait);
            if (late > maxBehindWall) {
                long slip = late - maxBehindWall;
                wallStart += slip;
                slippedNanos += slip;
            }
        }
        simNanos = target;
        return late;
    }

    /** How far the simulation is behind its (slipped) pace, zero for a virtual clock or when on time. */
    public Duration lag() {
        if (isVirtual()) {
            return Duration.ZERO;
        }
        long behind = wall.nanoTime() - wallStart - (long) (simNanos / speed);
        return Duration.ofNanos(Math.max(0, behind));
    }

    /**
     * Slips the schedule so that the clock is on time now, as if it had been paused since the last step
     * (a paced simulation that waited for something else than the wall clock). No effect on a virtual clock
     * or when the clock is ahead.
     */
    public void slipToNow() {
        if (isVirtual()) {
            return;
        }
        long behind = wall.nanoTime() - wallStart - (long) (simNanos / speed);
        if (behind > 0) {
            wallStart += behind;
            slippedNanos += behind;
        }
    }

    /** Wall time the schedule has slipped in all, because the clock was more than the maximum behind. */
    public Duration slipped() {
        return Duration.ofNanos(slippedNanos);
    }

    /** A {@link java.time.Clock} that reads this simulated time. */
    public Clock asClock() {
        return reading(this::now);
    }

    /** A {@link java.time.Clock} (UTC) whose instant is whatever {@code now} says: a simulated time source. */
    public static Clock reading(java.util.function.Supplier<Instant> now) {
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
                return now.get();
            }
        };
    }
}
