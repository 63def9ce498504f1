package org.robograph.nets.model;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/** An arc between a place and a transition (either direction), with optional bend points. */
public record Arc(Optional<String> id, String from, String to, ArcKind kind, List<Position> points) {
    public Arc {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(from, "from");
        Objects.requireNonNull(to, "to");
        Objects.requireNonNull(kind, "kind");
        points = List.copyOf(points);
    }

    public static Arc of(String from, String to) {
        return new Arc(Optional.empty(), from, to, ArcKind.NORMAL, List.of());
    }

    public static Arc of(String from, String to, ArcKind kind) {
        return new Arc(Optional.empty(), from, to, kind, List.of());
    }

    /** How problems name this arc: its id when it has one, else {@code from->to}. */
    public String label() {
        return id.orElse(from + "->" + to);
    }
}
