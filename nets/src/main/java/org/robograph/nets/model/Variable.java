package org.robograph.nets.model;

import java.util.Objects;
import java.util.Optional;

/** An instance variable; {@code initial} is evaluated with {@code params} in scope when the instance starts. */
public record Variable(String name, ValueType type, Optional<Expr> initial) {
    /** The conventional result variable, reported in {@code End_Petri_Net.result}. */
    public static final String RETURN = "return";

    public Variable {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(initial, "initial");
    }

    public static Variable of(String name, ValueType type, String initialExpr) {
        return new Variable(name, type, Optional.of(Expr.of(initialExpr)));
    }
}
