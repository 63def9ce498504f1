package org.robograph.dispatch.queue;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * Who holds a dispatcher's serial slot (NET-FORMAT.md "Dispatcher messages"). Serial tasks run one at a
 * time, queued by priority then arrival; a strictly higher-priority request suspends the running task.
 * When the slot frees it goes to the highest priority among suspended and queued tasks; on a tie the
 * suspended one (most recently suspended first) resumes before a queued one starts.
 * Pure bookkeeping: the caller starts, suspends and resumes the tasks it is told to.
 */
public final class SerialQueue<T> {
    private Entry<T> running;
    private final List<Entry<T>> suspended = new ArrayList<>();
    private final List<Entry<T>> queued = new ArrayList<>();
    private long arrivals;
    private long suspensions;

    /** What to do with a submitted task. */
    public sealed interface Admission<T> {
        /** The slot was free: start the task. */
        record Start<T>() implements Admission<T> {
        }

        /** Suspend {@code preempted}, then start the task. */
        record Preempt<T>(T preempted) implements Admission<T> {
        }

        /** Wait; {@code position} is 1-based in the queue. */
        record Queued<T>(int position) implements Admission<T> {
        }
    }

    /** Who gets the slot after it freed. */
    public sealed interface Next<T> {
        record Resume<T>(T task) implements Next<T> {
        }

        record Start<T>(T task) implements Next<T> {
        }
    }

    public Admission<T> submit(T task, int priority) {
        Objects.requireNonNull(task, "task");
        Entry<T> e = new Entry<>(task, priority, arrivals++);
        if (running == null) {
            running = e;
            return new Admission.Start<>();
        }
        if (priority > running.priority) {
            Entry<T> pre = running;
            pre.suspendedAt = suspensions++;
            suspended.add(pre);
            running = e;
            return new Admission.Preempt<>(pre.task);
        }
        queued.add(e);
        queued.sort(queueOrder());
        return new Admission.Queued<>(queued.indexOf(e) + 1);
    }

    /**
     * The running task finished (or was cancelled): hand the slot on. Returns who gets it, or empty when
     * nobody waits.
     */
    public Optional<Next<T>> release(T task) {
        if (running == null || !running.task.equals(task)) {
            throw new IllegalStateException(task + " does not hold the serial slot");
        }
        running = null;
        Entry<T> bestSuspended = suspended.stream()
                .max(Comparator.<Entry<T>>comparingInt(e -> e.priority).thenComparingLong(e -> e.suspendedAt))
                .orElse(null);
        Entry<T> bestQueued = queued.isEmpty() ? null : queued.get(0);
        if (bestSuspended != null && (bestQueued == null || bestSuspended.priority >= bestQueued.priority)) {
            suspended.remove(bestSuspended);
            running = bestSuspended;
            return Optional.of(new Next.Resume<>(bestSuspended.task));
        }
        if (bestQueued != null) {
            queued.remove(0);
            running = bestQueued;
            return Optional.of(new Next.Start<>(bestQueued.task));
        }
        return Optional.empty();
    }

    /** Takes a waiting (queued or suspended) task out, e.g. when it is cancelled. */
    public boolean remove(T task) {
        return queued.removeIf(e -> e.task.equals(task)) | suspended.removeIf(e -> e.task.equals(task));
    }

    public boolean isRunning(T task) {
        return running != null && running.task.equals(task);
    }

    public boolean isQueued(T task) {
        return queued.stream().anyMatch(e -> e.task.equals(task));
    }

    public Optional<T> running() {
        return Optional.ofNullable(running).map(e -> e.task);
    }

    /** Waiting tasks in the order they would start. */
    public List<T> queued() {
        return queued.stream().map(e -> e.task).toList();
    }

    /** Suspended tasks, the one that would resume first first. */
    public List<T> suspended() {
        return suspended.stream()
                .sorted(Comparator.<Entry<T>>comparingInt(e -> -e.priority).thenComparingLong(e -> -e.suspendedAt))
                .map(e -> e.task).toList();
    }

    /** Puts back a task as suspended (journal recovery), most recently suspended last. */
    public void restoreSuspended(T task, int priority) {
        Entry<T> e = new Entry<>(task, priority, arrivals++);
        e.suspendedAt = suspensions++;
        suspended.add(e);
    }

    /** Puts back a queued task (journal recovery), in arrival order. */
    public void restoreQueued(T task, int priority) {
        queued.add(new Entry<>(task, priority, arrivals++));
        queued.sort(queueOrder());
    }

    /** Puts back the running task (journal recovery). */
    public void restoreRunning(T task, int priority) {
        running = new Entry<>(task, priority, arrivals++);
    }

    private Comparator<Entry<T>> queueOrder() {
        return Comparator.<Entry<T>>comparingInt(e -> -e.priority).thenComparingLong(e -> e.arrival);
    }

    private static final class Entry<T> {
        final T task;
        final int priority;
        final long arrival;
        long suspendedAt;

        Entry(T task, int priority, long arrival) {
            this.task = task;
            this.priority = priority;
            this.arrival = arrival;
        }
    }
}
