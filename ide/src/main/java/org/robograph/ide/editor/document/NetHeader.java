package org.robograph.ide.editor.document;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.Variable;

/** The net-level part of a document: name, description, parameters and variables. */
public record NetHeader(String name, Optional<String> description, List<Parameter> parameters,
                        List<Variable> variables) {
    public NetHeader {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(description, "description");
        parameters = List.copyOf(parameters);
        variables = List.copyOf(variables);
    }

    public static NetHeader named(String name) {
        return new NetHeader(name, Optional.empty(), List.of(), List.of());
    }

    public NetHeader withName(String n) {
        return new NetHeader(n, description, parameters, variables);
    }

    public NetHeader withDescription(Optional<String> d) {
        return new NetHeader(name, d, parameters, variables);
    }

    public NetHeader withParameters(List<Parameter> p) {
        return new NetHeader(name, description, p, variables);
    }

    public NetHeader withVariables(List<Variable> v) {
        return new NetHeader(name, description, parameters, v);
    }
}
