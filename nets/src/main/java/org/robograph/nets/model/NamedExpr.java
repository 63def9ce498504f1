package org.robograph.nets.model;

import java.util.Objects;

/** A name bound to an expression: a published field, or a sub-net argument. */
public record NamedExpr(String name, Expr value) {
    public NamedExpr {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(value, "value");
    }

    public static NamedExpr of(String name, String expr) {
        return new NamedExpr(name, Expr.of(expr));
    }
}
