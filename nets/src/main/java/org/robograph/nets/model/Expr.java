package org.robograph.nets.model;

import java.util.Objects;

/**
 * The source text of an expression as written in a net (guard, field, argument...).
 * The model keeps text only; {@code org.robograph.nets.expr} compiles and evaluates it.
 */
public record Expr(String source) {
    public Expr {
        Objects.requireNonNull(source, "source");
    }

    public static Expr of(String source) {
        return new Expr(source);
    }

    @Override
    public String toString() {
        return source;
    }
}
