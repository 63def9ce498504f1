package org.robograph.nets.expr;

import java.util.Set;

/** What static checking may assume exists: the net's parameters and variables. */
public record DeclaredNames(Set<String> params, Set<String> vars) {
    public DeclaredNames {
        params = Set.copyOf(params);
        vars = Set.copyOf(vars);
    }

    public static DeclaredNames none() {
        return new DeclaredNames(Set.of(), Set.of());
    }
}
