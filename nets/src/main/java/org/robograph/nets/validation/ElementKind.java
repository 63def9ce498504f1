package org.robograph.nets.validation;

import java.util.Locale;

/** The kinds of net element a problem can point at. */
public enum ElementKind {
    NET, PARAMETER, VARIABLE, PLACE, TRANSITION, ARC;

    /** How messages name the kind: {@code place}, {@code transition}, ... */
    public String word() {
        return switch (this) {
            case PARAMETER -> "parameter";
            case VARIABLE -> "variable";
            default -> name().toLowerCase(Locale.ROOT);
        };
    }
}
