package org.robograph.agent.app;

import java.util.Objects;

/**
 * Whether a reading goes out on the bus: while it changes, at most once per {@code period} (on average:
 * the schedule steps by the period, so readings arriving at 50 Hz go out at 20 Hz, not every third one);
 * while it stays the same, once per {@code keepAlive}, so that a subscriber can tell a still robot from a
 * dead publisher. A reading held back because it came too early goes out at the next due one if it still
 * differs from the last one sent. Times in seconds of robot time; not thread-safe.
 */
public final class RateGate<T> {
    private static final double EPS = 1e-9;

    private final double period;
    private final double keepAlive;
    private double next = Double.NEGATIVE_INFINITY;
    private double last = Double.NEGATIVE_INFINITY;
    private T sent;
    private boolean any;

    /** {@code period} 0: every change goes out. */
    public RateGate(double period, double keepAlive) {
        if (period < 0 || !(keepAlive > 0)) {
            throw new IllegalArgumentException("need period >= 0 and keepAlive > 0, got " + period + ", " + keepAlive);
        }
        this.period = period;
        this.keepAlive = keepAlive;
    }

    /** True when {@code value}, read at {@code now}, is to be published (and is then taken as sent). */
    public boolean offer(T value, double now) {
        boolean changed = !any || !Objects.equals(value, sent);
        boolean due = now + EPS >= next;
        if (!(changed && due) && now - last + EPS < keepAlive) {
            return false;
        }
        next = next + period < now ? now + period : next + period;
        last = now;
        sent = value;
        any = true;
        return true;
    }
}
