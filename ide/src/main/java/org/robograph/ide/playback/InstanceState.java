package org.robograph.ide.playback;

import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * One net instance as the log shows it at a point: who runs it, which net (by hash of the XML stored in
 * the log), its state ({@code running}, {@code suspended}, {@code queued}, {@code ended:ok}...), its
 * marking, its variables and the transition fired last (for the highlight).
 */
public record InstanceState(String dispatcher, String id, String net, String hash, String state,
                            List<String> marking, Map<String, Object> vars, Optional<String> lastFired) {
    public InstanceState {
        marking = List.copyOf(marking);
        vars = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(vars));
    }

    /** The tab key: {@code dispatcher id}. */
    public String key() {
        return dispatcher + " " + id;
    }
}
