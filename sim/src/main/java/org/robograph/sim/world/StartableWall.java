package org.robograph.sim.world;

/**
 * Wall time that stands still until {@link #start()}: a paced {@link SimClock} built on it counts from the
 * moment the simulation starts stepping, not from its construction, so that the seconds spent connecting
 * agents are not "caught up" at full speed afterwards (which would break the control loops).
 */
public final class StartableWall implements SimClock.Wall {
    private volatile long startedAt = -1;

    public void start() {
        startedAt = System.nanoTime();
    }

    @Override
    public long nanoTime() {
        long s = startedAt;
        return s < 0 ? 0 : System.nanoTime() - s;
    }

    @Override
    public void sleepNanos(long nanos) throws InterruptedException {
        SimClock.Wall.SYSTEM.sleepNanos(nanos);
    }
}
