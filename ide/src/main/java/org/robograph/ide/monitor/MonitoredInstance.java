package org.robograph.ide.monitor;

import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * One running (or ended) net instance of a dispatcher, as the monitor knows it now. {@code params} and
 * {@code timers} (seconds left) come with snapshots, {@code timersAt} is the dispatcher time of that
 * snapshot; {@code clock} is the latest dispatcher time known, learned at wall time {@code clockWallMs}.
 */
public record MonitoredInstance(String dispatcher, String id, String net, String hash, String state,
                                List<String> marking, Map<String, Object> vars, Optional<String> lastFired,
                                String owner, int priority, long seq, Map<String, Object> params,
                                Map<String, Double> timers, double timersAt, double clock, long clockWallMs) {
    public MonitoredInstance {
        marking = List.copyOf(marking);
        vars = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(vars));
        params = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(params));
        timers = Map.copyOf(timers);
    }

    public String key() {
        return dispatcher + " " + id;
    }

    /** The dispatcher's time now, estimated from the last time it told and the wall time since (real-time pace). */
    public double clockAt(long wallMs) {
        return clock + Math.max(0, wallMs - clockWallMs) / 1000.0;
    }

    /** Seconds left on a timer at wall time {@code wallMs}, if it was running at the last snapshot. */
    public Optional<Double> timerRemaining(String name, long wallMs) {
        Double left = timers.get(name);
        return left == null ? Optional.empty() : Optional.of(Math.max(0, left - (clockAt(wallMs) - timersAt)));
    }
}
