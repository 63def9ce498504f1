package org.robograph.dispatch;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import org.robograph.dispatch.engine.StatusKind;

/**
 * One {@code Petri_Net_Status}: every change of an instance, numbered per dispatcher. {@code vars} holds
 * the variables changed since the instance's previous status event. For {@code ended}, {@code status},
 * {@code result} and {@code error}; for {@code queued}, {@code position}.
 */
public record StatusEvent(String dispatcher, long seq, double time, StatusKind kind, String id, String net,
                          Optional<String> transition, List<String> marking, Map<String, Object> vars,
                          Optional<String> status, Optional<Object> result, Optional<String> error,
                          int position) {
    public StatusEvent {
        Objects.requireNonNull(kind, "kind");
        marking = List.copyOf(marking);
        vars = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(vars));
    }

    /** The wire payload of {@code Petri_Net_Status}. */
    public Map<String, Object> toData() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("dispatcher", dispatcher);
        m.put("seq", seq);
        m.put("time", time);
        m.put("kind", kind.wireName());
        m.put("id", id);
        m.put("net", net);
        transition.ifPresent(t -> m.put("transition", t));
        m.put("marking", marking);
        if (!vars.isEmpty()) {
            m.put("vars", vars);
        }
        status.ifPresent(s -> m.put("status", s));
        if (status.isPresent()) {
            m.put("result", result.orElse(null));
            m.put("error", error.orElse(null));
        }
        if (kind == StatusKind.QUEUED) {
            m.put("position", position);
        }
        return m;
    }
}
