package org.robograph.agent.can;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import org.robograph.agent.can.internal.ReceiveQueue;

/**
 * A node on an in-process CAN network. Every node sees every frame but its own, as on a real bus.
 *
 * <p>A network made by {@link #network()} delivers each frame at once, on the sender's thread. A
 * network made by {@link #network(long, Clock)} models a bus of that bit rate: frames wait for
 * the bus, win it by identifier priority (lower wins, as in CAN arbitration) and arrive when their
 * last bit is on the wire (worst-case bit stuffing), so a flood shows up as delivery delay. On such
 * a network frames are delivered by {@link Network#deliverDue()}, which every send also calls: on
 * a virtual clock advance the clock and call it; {@link #realTimeNetwork(long)} runs its own
 * delivery thread.
 */
public final class LoopbackCanBus implements CanBus {

    private final Network network;
    private final String name;
    private final ReceiveQueue receiver;

    private LoopbackCanBus(Network network, String name, int queueCapacity) {
        this.network = network;
        this.name = name;
        this.receiver = new ReceiveQueue(queueCapacity);
    }

    /** A network without bit-rate limit: delivery is immediate. */
    public static Network network() {
        return new Network(0, null, false);
    }

    /** A network with bus-load accounting at {@code bitRate} bit/s on {@code clock}. */
    public static Network network(long bitRate, Clock clock) {
        if (bitRate <= 0) {
            throw new IllegalArgumentException("bit rate must be positive, got " + bitRate);
        }
        return new Network(bitRate, Objects.requireNonNull(clock, "clock"), false);
    }

    /** A network with bus-load accounting at {@code bitRate} bit/s on the system clock, with its own delivery thread. */
    public static Network realTimeNetwork(long bitRate) {
        if (bitRate <= 0) {
            throw new IllegalArgumentException("bit rate must be positive, got " + bitRate);
        }
        return new Network(bitRate, Clock.systemUTC(), true);
    }

    /**
     * Bits a classic CAN frame occupies on the wire including the interframe space, with the
     * worst-case number of stuff bits (one per four bits of the stuffed region).
     */
    public static int frameBits(CanFrame frame) {
        int dataBits = frame.remote() ? 0 : 8 * frame.length();
        if (frame.extended()) {
            return 67 + dataBits + (54 + dataBits - 1) / 4;
        }
        return 47 + dataBits + (34 + dataBits - 1) / 4;
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public void send(CanFrame frame) throws CanBusException {
        Objects.requireNonNull(frame, "frame");
        if (receiver.isClosed()) {
            throw new CanBusException("loopback node '" + name + "' is closed");
        }
        network.transmit(this, frame);
    }

    @Override
    public Registration onReceive(Consumer<CanFrame> listener) {
        return receiver.addListener(Objects.requireNonNull(listener, "listener"));
    }

    @Override
    public Optional<CanFrame> receive(Duration timeout) {
        return receiver.take(timeout);
    }

    @Override
    public void setFilters(List<CanFilter> filters) {
        receiver.setFilters(filters);
    }

    /** Frames dropped because nobody read them and the receive queue was full. */
    public long overruns() {
        return receiver.overruns();
    }

    @Override
    public void close() {
        receiver.close();
        network.nodes.remove(this);
    }

    @Override
    public String toString() {
        return "loopback:" + name;
    }

    /** Traffic counters of a network. */
    public record Stats(long framesSent, long framesDelivered, long bits, Duration busy, Duration elapsed, int waiting) {
        /** Share of the elapsed time the bus was busy, 0..100; 0 without a bit rate. */
        public double busLoadPercent() {
            return elapsed.isZero() ? 0 : 100.0 * busy.toNanos() / elapsed.toNanos();
        }
    }

    /** The shared medium: the set of nodes and, with a bit rate, the transmit queue. */
    public static final class Network implements AutoCloseable {
        private final long bitRate;
        private final Clock clock;
        private final List<LoopbackCanBus> nodes = new CopyOnWriteArrayList<>();
        private final List<Pending> waiting = new ArrayList<>();
        private final ThreadLocal<Deque<Pending>> delivering = ThreadLocal.withInitial(ArrayDeque::new);
        private final Thread deliveryThread;
        private Pending onWire;
        private Instant busFreeAt;
        private Instant statsStart;
        private long seq;
        private long framesSent;
        private long framesDelivered;
        private long bits;
        private long busyNanos;
        private volatile boolean closed;

        private Network(long bitRate, Clock clock, boolean ownThread) {
            this.bitRate = bitRate;
            this.clock = clock;
            if (clock != null) {
                busFreeAt = clock.instant();
                statsStart = busFreeAt;
            }
            if (ownThread) {
                deliveryThread = new Thread(this::deliveryLoop, "loopback-can-delivery");
                deliveryThread.setDaemon(true);
                deliveryThread.start();
            } else {
                deliveryThread = null;
            }
        }

        /** Adds a node; queues up to 4096 unread frames. */
        public LoopbackCanBus openNode(String name) {
            return openNode(name, 4096);
        }

        public LoopbackCanBus openNode(String name, int queueCapacity) {
            checkOpen();
            LoopbackCanBus node = new LoopbackCanBus(this, Objects.requireNonNull(name, "name"), queueCapacity);
            nodes.add(node);
            return node;
        }

        /** The configured bit rate, 0 when unlimited. */
        public long bitRate() {
            return bitRate;
        }

        /** Delivers every frame whose transmission has ended by now; returns how many. */
        public int deliverDue() {
            if (clock == null) {
                return 0;
            }
            List<Pending> ready = new ArrayList<>();
            synchronized (this) {
                Instant now = clock.instant();
                while (true) {
                    if (onWire != null) {
                        if (onWire.end.isAfter(now)) {
                            break;
                        }
                        ready.add(onWire);
                        busFreeAt = onWire.end;
                        onWire = null;
                        framesDelivered++;
                    }
                    if (waiting.isEmpty()) {
                        break;
                    }
                    Instant earliest = waiting.stream().map(p -> p.queuedAt).min(Instant::compareTo).orElseThrow();
                    Instant start = busFreeAt.isAfter(earliest) ? busFreeAt : earliest;
                    Pending best = null;
                    for (Pending p : waiting) {
                        if (!p.queuedAt.isAfter(start) && (best == null || p.compareTo(best) < 0)) {
                            best = p;
                        }
                    }
                    waiting.remove(best);
                    long nanos = frameBits(best.frame) * 1_000_000_000L / bitRate;
                    best.end = start.plusNanos(nanos);
                    busyNanos += nanos;
                    onWire = best;
                }
                if (deliveryThread != null) {
                    notifyAll();
                }
            }
            ready.forEach(this::deliver);
            return ready.size();
        }

        /** When the frame now on the wire (or the next one) will have been delivered; empty when idle. */
        public synchronized Optional<Instant> nextDelivery() {
            return onWire != null ? Optional.of(onWire.end) : Optional.empty();
        }

        public synchronized Stats stats() {
            if (clock == null) {
                return new Stats(framesSent, framesDelivered, bits, Duration.ZERO, Duration.ZERO, 0);
            }
            Instant now = clock.instant();
            long busy = busyNanos;
            if (onWire != null && onWire.end.isAfter(now)) {
                busy -= Duration.between(now, onWire.end).toNanos();
            }
            return new Stats(framesSent, framesDelivered, bits, Duration.ofNanos(busy),
                    Duration.between(statsStart, now), waiting.size() + (onWire != null ? 1 : 0));
        }

        /** Starts a new measurement window for {@link Stats#busLoadPercent()}. */
        public synchronized void resetStats() {
            framesSent = 0;
            framesDelivered = 0;
            bits = 0;
            busyNanos = 0;
            if (clock != null) {
                statsStart = clock.instant();
                if (onWire != null && onWire.end.isAfter(statsStart)) {
                    busyNanos = Duration.between(statsStart, onWire.end).toNanos();
                }
            }
        }

        @Override
        public void close() {
            closed = true;
            for (LoopbackCanBus node : nodes) {
                node.close();
            }
            if (deliveryThread != null) {
                deliveryThread.interrupt();
            }
        }

        private Network checkOpen() {
            if (closed) {
                throw new IllegalStateException("loopback CAN network is closed");
            }
            return this;
        }

        private void transmit(LoopbackCanBus sender, CanFrame frame) throws CanBusException {
            if (closed) {
                throw new CanBusException("loopback CAN network is closed");
            }
            Pending p;
            synchronized (this) {
                framesSent++;
                bits += frameBits(frame);
                p = new Pending(sender, frame, seq++, clock == null ? null : clock.instant());
                if (clock != null) {
                    waiting.add(p);
                }
            }
            if (clock == null) {
                synchronized (this) {
                    framesDelivered++;
                }
                deliver(p);
            } else {
                deliverDue();
            }
        }

        /** Hands a frame to every other node; frames sent by listeners during delivery are queued behind it. */
        private void deliver(Pending p) {
            Deque<Pending> queue = delivering.get();
            boolean outermost = queue.isEmpty();
            queue.add(p);
            if (!outermost) {
                return;
            }
            try {
                while (!queue.isEmpty()) {
                    Pending next = queue.peek();
                    for (LoopbackCanBus node : nodes) {
                        if (node != next.sender) {
                            node.receiver.deliver(next.frame);
                        }
                    }
                    queue.poll();
                }
            } finally {
                queue.clear();
            }
        }

        private void deliveryLoop() {
            while (!closed) {
                deliverDue();
                synchronized (this) {
                    try {
                        if (onWire == null) {
                            wait(100);
                        } else {
                            long nanos = Duration.between(clock.instant(), onWire.end).toNanos();
                            if (nanos > 0) {
                                wait(nanos / 1_000_000, (int) (nanos % 1_000_000));
                            }
                        }
                    } catch (InterruptedException e) {
                        return;
                    }
                }
            }
        }
    }

    private static final class Pending implements Comparable<Pending> {
        final LoopbackCanBus sender;
        final CanFrame frame;
        final long seq;
        final Instant queuedAt;
        Instant end;

        Pending(LoopbackCanBus sender, CanFrame frame, long seq, Instant queuedAt) {
            this.sender = sender;
            this.frame = frame;
            this.seq = seq;
            this.queuedAt = queuedAt;
        }

        /** CAN arbitration: the identifier field and then the RTR/SRR/IDE bits, dominant (0) wins. */
        long arbitrationKey() {
            long rtr = frame.remote() ? 1 : 0;
            if (frame.extended()) {
                long base = frame.id() >>> 18;
                return base << 21 | 1L << 20 | 1L << 19 | (frame.id() & 0x3FFFFL) << 1 | rtr;
            }
            return (long) frame.id() << 21 | rtr << 20;
        }

        @Override
        public int compareTo(Pending o) {
            int c = Long.compare(arbitrationKey(), o.arbitrationKey());
            return c != 0 ? c : Long.compare(seq, o.seq);
        }
    }
}
