package org.robograph.nets.model;

import java.util.Objects;
import java.util.Optional;

/** A typed input of a net; {@code defaultValue} is an expression evaluated without context. */
public record Parameter(String name, ValueType type, Optional<Expr> defaultValue) {
    public Parameter {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(defaultValue, "defaultValue");
    }

    public static Parameter required(String name, ValueType type) {
        return new Parameter(name, type, Optional.empty());
    }

    public static Parameter withDefault(String name, ValueType type, String defaultExpr) {
        return new Parameter(name, type, Optional.of(Expr.of(defaultExpr)));
    }
}
