package org.robograph.agent.can.internal;

import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanFilter;
import org.robograph.agent.can.CanFrame;

/**
 * The receive side of one bus node: filters, listeners and a bounded queue for blocking reads.
 * When the queue is full the oldest frame is dropped (a CAN controller overruns the same way) and
 * {@link #overruns()} counts it.
 */
public final class ReceiveQueue {
    private static final CanFrame CLOSED = CanFrame.standard(0);

    private final LinkedBlockingQueue<CanFrame> queue;
    private final List<Consumer<CanFrame>> listeners = new CopyOnWriteArrayList<>();
    private volatile List<CanFilter> filters = List.of(CanFilter.ALL);
    private final AtomicLong overruns = new AtomicLong();
    private volatile boolean closed;

    public ReceiveQueue(int capacity) {
        queue = new LinkedBlockingQueue<>(capacity);
    }

    public void setFilters(List<CanFilter> filters) {
        this.filters = List.copyOf(filters);
    }

    public boolean accepts(CanFrame frame) {
        List<CanFilter> fs = filters;
        // indexed: every frame passes every node's filters, and an iterator per call is most of a bus's garbage
        for (int i = 0; i < fs.size(); i++) {
            if (fs.get(i).matches(frame)) {
                return true;
            }
        }
        return false;
    }

    /** Hands a frame that arrived from the bus to the listeners or the queue, if it passes the filters. */
    public void deliver(CanFrame frame) {
        if (closed || !accepts(frame)) {
            return;
        }
        if (!listeners.isEmpty()) {
            for (Consumer<CanFrame> l : listeners) {
                l.accept(frame);
            }
            return;
        }
        while (!queue.offer(frame)) {
            if (queue.poll() != null) {
                overruns.incrementAndGet();
            }
        }
    }

    public CanBus.Registration addListener(Consumer<CanFrame> listener) {
        listeners.add(listener);
        return () -> listeners.remove(listener);
    }

    public Optional<CanFrame> take(Duration timeout) {
        if (closed) {
            return Optional.empty();
        }
        try {
            CanFrame f = queue.poll(timeout.toNanos(), TimeUnit.NANOSECONDS);
            if (f == null || f == CLOSED) {
                return Optional.empty();
            }
            return Optional.of(f);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            return Optional.empty();
        }
    }

    public long overruns() {
        return overruns.get();
    }

    public boolean isClosed() {
        return closed;
    }

    /** Wakes blocked readers; later frames are discarded. */
    public void close() {
        closed = true;
        queue.clear();
        queue.offer(CLOSED);
    }
}
