package org.robograph.ide.monitor;

import java.util.List;
import java.util.Map;
import java.util.Optional;

/** One running (or ended) net instance of a dispatcher, as the monitor knows it now. */
public record MonitoredInstance(String dispatcher, String id, String net, String hash, String state,
                                List<String> marking, Map<String, Object> vars, Optional<String> lastFired,
                                String owner, int priority, long seq) {
    public MonitoredInstance {
        marking = List.copyOf(marking);
        vars = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(vars));
    }

    public String key() {
        return dispatcher + " " + id;
    }
}
