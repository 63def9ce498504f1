package org.robograph.ide.editor.document;

import java.util.Objects;

/**
 * Names one element on the canvas: a place or transition by id, an arc by {@code from->to}
 * (arcs are unique per direction, so the pair identifies one).
 */
public record ElementKey(Kind kind, String id) {
    public enum Kind { PLACE, TRANSITION, ARC }

    public ElementKey {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(id, "id");
    }

    public static ElementKey place(String id) {
        return new ElementKey(Kind.PLACE, id);
    }

    public static ElementKey transition(String id) {
        return new ElementKey(Kind.TRANSITION, id);
    }

    public static ElementKey arc(String from, String to) {
        return new ElementKey(Kind.ARC, from + "->" + to);
    }

    public boolean isNode() {
        return kind != Kind.ARC;
    }
}
