package org.robograph.dispatch.engine;

import java.time.Clock;
import java.time.Instant;
import java.time.ZoneId;
import java.time.ZoneOffset;

/** A clock that only moves when told to; starts at the epoch, so {@code now} reads as seconds since start. */
public final class VirtualClock extends Clock {
    private volatile long nanos;

    public long nanos() {
        return nanos;
    }

    public double seconds() {
        return nanos / 1e9;
    }

    /** Moves the clock to {@code nanos}; it never goes back. */
    public void set(long nanos) {
        if (nanos < this.nanos) {
            throw new IllegalArgumentException("virtual time cannot go back from " + this.nanos + " to " + nanos);
        }
        this.nanos = nanos;
    }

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
        return Instant.ofEpochSecond(0, nanos);
    }

    @Override
    public long millis() {
        return nanos / 1_000_000;
    }
}
