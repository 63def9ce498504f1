package org.robograph.ide.monitor;

import java.time.Instant;
import java.util.Map;

/** The last message of a type from one sender that the monitor saw: the inspector's row. */
public record SeenMessage(String type, String from, Instant time, Map<String, Object> fields) {
    public SeenMessage {
        fields = java.util.Collections.unmodifiableMap(new java.util.LinkedHashMap<>(fields));
    }
}
