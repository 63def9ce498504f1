package org.robograph.agent.can.device;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import org.robograph.agent.can.CanFrame;

/**
 * Watches the heartbeats of CAN nodes and reports a node that stays silent longer than its
 * timeout, once per silence, and again when it comes back. Time comes from the injected clock;
 * nothing happens between calls: feed it frames with {@link #onFrame(CanFrame)} and call
 * {@link #check()} periodically (at {@link #nextDeadline()} at the latest).
 */
public final class HeartbeatMonitor {

    /** What the monitor reports. */
    public interface Listener {
        /** Node {@code nodeId} has sent no heartbeat for {@code silentFor}, more than its timeout. */
        void silent(int nodeId, Duration silentFor);

        /** A node reported silent sends heartbeats again. */
        default void recovered(int nodeId) {
        }
    }

    private final Clock clock;
    private final Listener listener;
    private final Map<Integer, Watch> watches = new HashMap<>();

    public HeartbeatMonitor(Clock clock, Listener listener) {
        this.clock = clock;
        this.listener = listener;
    }

    /** Expects heartbeats from {@code nodeId} at least every {@code timeout}, counting from now. */
    public synchronized void watch(int nodeId, Duration timeout) {
        if (timeout.isNegative() || timeout.isZero()) {
            throw new IllegalArgumentException("heartbeat timeout must be positive, got " + timeout);
        }
        watches.put(nodeId, new Watch(timeout, clock.instant()));
    }

    public synchronized void unwatch(int nodeId) {
        watches.remove(nodeId);
    }

    /** Takes note of a heartbeat frame (0x701..0x77F); other frames are ignored. */
    public void onFrame(CanFrame frame) {
        int id = frame.id();
        if (!frame.extended() && !frame.remote() && id > DeviceCodec.HEARTBEAT && id <= DeviceCodec.HEARTBEAT + 0x7F) {
            heartbeat(id - DeviceCodec.HEARTBEAT);
        }
    }

    /** Takes note of a heartbeat from {@code nodeId} now. */
    public void heartbeat(int nodeId) {
        boolean recovered;
        synchronized (this) {
            Watch w = watches.get(nodeId);
            if (w == null) {
                return;
            }
            w.lastSeen = clock.instant();
            recovered = w.reported;
            w.reported = false;
        }
        if (recovered) {
            listener.recovered(nodeId);
        }
    }

    /** Reports every node whose timeout has passed and that was not reported yet. */
    public void check() {
        Instant now = clock.instant();
        List<Map.Entry<Integer, Duration>> report = new ArrayList<>();
        synchronized (this) {
            for (Map.Entry<Integer, Watch> e : watches.entrySet()) {
                Watch w = e.getValue();
                Duration silentFor = Duration.between(w.lastSeen, now);
                if (!w.reported && silentFor.compareTo(w.timeout) > 0) {
                    w.reported = true;
                    report.add(Map.entry(e.getKey(), silentFor));
                }
            }
        }
        report.sort(Map.Entry.comparingByKey());
        report.forEach(e -> listener.silent(e.getKey(), e.getValue()));
    }

    /** Nodes currently reported silent. */
    public synchronized Set<Integer> silentNodes() {
        Set<Integer> s = new TreeSet<>();
        watches.forEach((n, w) -> {
            if (w.reported) {
                s.add(n);
            }
        });
        return s;
    }

    /** The earliest instant at which a watched node not yet reported would become silent. */
    public synchronized Optional<Instant> nextDeadline() {
        return watches.values().stream().filter(w -> !w.reported).map(w -> w.lastSeen.plus(w.timeout)).min(Instant::compareTo);
    }

    private static final class Watch {
        final Duration timeout;
        Instant lastSeen;
        boolean reported;

        Watch(Duration timeout, Instant lastSeen) {
            this.timeout = timeout;
            this.lastSeen = lastSeen;
        }
    }
}
