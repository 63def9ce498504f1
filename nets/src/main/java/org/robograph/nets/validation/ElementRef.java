package org.robograph.nets.validation;

import java.util.Objects;

/**
 * Names one element of a net: a place or transition by id, a parameter or variable by name, an arc by
 * {@link org.robograph.nets.model.Arc#label()}, the net by its name.
 */
public record ElementRef(ElementKind kind, String id) {
    public ElementRef {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(id, "id");
    }

    public static ElementRef net(String name) {
        return new ElementRef(ElementKind.NET, name);
    }

    public static ElementRef place(String id) {
        return new ElementRef(ElementKind.PLACE, id);
    }

    public static ElementRef transition(String id) {
        return new ElementRef(ElementKind.TRANSITION, id);
    }

    public static ElementRef arc(String label) {
        return new ElementRef(ElementKind.ARC, label);
    }

    public static ElementRef parameter(String name) {
        return new ElementRef(ElementKind.PARAMETER, name);
    }

    public static ElementRef variable(String name) {
        return new ElementRef(ElementKind.VARIABLE, name);
    }

    @Override
    public String toString() {
        return kind.word() + " '" + id + "'";
    }
}
