package org.robograph.ide.editor.document;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Position;

/** An arc in the editor document; {@code id} is the optional id of the file, kept as written. */
public record ArcEdge(Optional<String> id, String from, String to, ArcKind kind, List<Position> points) {
    public ArcEdge {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(from, "from");
        Objects.requireNonNull(to, "to");
        Objects.requireNonNull(kind, "kind");
        points = List.copyOf(points);
    }

    public static ArcEdge of(String from, String to, ArcKind kind) {
        return new ArcEdge(Optional.empty(), from, to, kind, List.of());
    }

    public ArcEdge withKind(ArcKind k) {
        return new ArcEdge(id, from, to, k, points);
    }

    public ArcEdge withPoints(List<Position> p) {
        return new ArcEdge(id, from, to, kind, p);
    }

    public ArcEdge withEnds(String newFrom, String newTo) {
        return new ArcEdge(id, newFrom, newTo, kind, points);
    }

    /** How validation problems name this arc (see {@code Arc.label()}). */
    public String label() {
        return id.orElse(from + "->" + to);
    }

    public ElementKey key() {
        return ElementKey.arc(from, to);
    }

    public boolean touches(String nodeId) {
        return from.equals(nodeId) || to.equals(nodeId);
    }
}
