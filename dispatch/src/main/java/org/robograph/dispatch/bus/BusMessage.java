package org.robograph.dispatch.bus;

import java.util.Map;
import java.util.Objects;
import java.util.Optional;

/**
 * One message as a dispatcher sees it: its type, its sender (stamped by the bus), the receiver it was
 * addressed to if any, and its payload (plain JSON-like values: Map, List, String, Number, Boolean, null).
 */
public record BusMessage(String type, String from, Optional<String> to, Map<String, Object> data) {
    public BusMessage {
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(from, "from");
        Objects.requireNonNull(to, "to");
        Objects.requireNonNull(data, "data");
    }

    public static BusMessage of(String type, String from, Map<String, Object> data) {
        return new BusMessage(type, from, Optional.empty(), data);
    }

    public static BusMessage to(String type, String from, String to, Map<String, Object> data) {
        return new BusMessage(type, from, Optional.of(to), data);
    }
}
