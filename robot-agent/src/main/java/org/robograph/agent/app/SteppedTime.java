package org.robograph.agent.app;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.PriorityQueue;

/**
 * Robot time driven from outside: the clock is someone else's (a simulator's virtual clock) and due
 * timers run when that someone calls {@link #runDue()} after moving its clock, on the caller's thread.
 */
public final class SteppedTime implements RobotTime {
    private final Clock clock;
    private final PriorityQueue<Entry> queue = new PriorityQueue<>();
    private long seq;

    public SteppedTime(Clock clock) {
        this.clock = clock;
    }

    @Override
    public Clock clock() {
        return clock;
    }

    @Override
    public synchronized Cancellable schedule(Duration delay, Runnable task) {
        Entry e = new Entry(clock.instant().plus(delay.isNegative() ? Duration.ZERO : delay), seq++, task);
        queue.add(e);
        return () -> e.cancelled = true;
    }

    /** Runs every task due by the clock's now, in order of due time then scheduling; returns how many. */
    public int runDue() {
        Instant now = clock.instant();
        int n = 0;
        while (true) {
            List<Entry> due = new ArrayList<>();
            synchronized (this) {
                while (!queue.isEmpty() && !queue.peek().at.isAfter(now)) {
                    due.add(queue.poll());
                }
            }
            if (due.isEmpty()) {
                return n;
            }
            for (Entry e : due) {
                if (!e.cancelled) {
                    e.task.run();
                    n++;
                }
            }
        }
    }

    /** Tasks waiting (cancelled ones included until they come due). */
    public synchronized int pending() {
        return queue.size();
    }

    private static final class Entry implements Comparable<Entry> {
        final Instant at;
        final long seq;
        final Runnable task;
        volatile boolean cancelled;

        Entry(Instant at, long seq, Runnable task) {
            this.at = at;
            this.seq = seq;
            this.task = task;
        }

        @Override
        public int compareTo(Entry o) {
            int c = at.compareTo(o.at);
            return c != 0 ? c : Long.compare(seq, o.seq);
        }
    }
}
