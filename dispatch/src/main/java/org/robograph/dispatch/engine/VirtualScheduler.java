package org.robograph.dispatch.engine;

import java.util.PriorityQueue;

/**
 * Virtual time: tasks run when {@link #advanceTo} or {@link #runNext} reaches them, in order of due time
 * and, for equal times, in the order they were scheduled. Not thread-safe: one driver thread.
 */
public final class VirtualScheduler implements Scheduler {
    private final VirtualClock clock;
    private final PriorityQueue<Entry> queue = new PriorityQueue<>();
    private long seq;

    public VirtualScheduler(VirtualClock clock) {
        this.clock = clock;
    }

    public VirtualClock clock() {
        return clock;
    }

    @Override
    public Cancellable schedule(long delayNanos, Runnable task) {
        return scheduleAt(clock.nanos() + Math.max(0, delayNanos), task);
    }

    /** Schedules at an absolute virtual time (not before now). */
    public Cancellable scheduleAt(long atNanos, Runnable task) {
        Entry e = new Entry(Math.max(atNanos, clock.nanos()), seq++, task);
        queue.add(e);
        return () -> e.cancelled = true;
    }

    /** Runs every task due up to {@code nanos} (including ones they schedule), then sets the clock there. */
    public void advanceTo(long nanos) {
        while (true) {
            Entry head = peekLive();
            if (head == null || head.at > nanos) {
                break;
            }
            queue.poll();
            clock.set(head.at);
            head.task.run();
        }
        clock.set(Math.max(nanos, clock.nanos()));
    }

    public void advanceBy(double seconds) {
        advanceTo(clock.nanos() + Math.round(seconds * 1e9));
    }

    /** Runs the next task, moving the clock to it; false when nothing is scheduled. */
    public boolean runNext() {
        Entry head = peekLive();
        if (head == null) {
            return false;
        }
        queue.poll();
        clock.set(head.at);
        head.task.run();
        return true;
    }

    /** Due time of the next task, or {@code Long.MAX_VALUE}. */
    public long nextDue() {
        Entry head = peekLive();
        return head == null ? Long.MAX_VALUE : head.at;
    }

    private Entry peekLive() {
        Entry head = queue.peek();
        while (head != null && head.cancelled) {
            queue.poll();
            head = queue.peek();
        }
        return head;
    }

    private static final class Entry implements Comparable<Entry> {
        final long at;
        final long seq;
        final Runnable task;
        volatile boolean cancelled;

        Entry(long at, long seq, Runnable task) {
            this.at = at;
            this.seq = seq;
            this.task = task;
        }

        @Override
        public int compareTo(Entry o) {
            int c = Long.compare(at, o.at);
            return c != 0 ? c : Long.compare(seq, o.seq);
        }
    }
}
