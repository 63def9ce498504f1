package org.robograph.nets.model;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * A task net: immutable, compared by content. Build one with {@link #builder(String)} or read it with
 * {@code org.robograph.nets.xml.NetReader}; either way it is validated before anyone runs it.
 * Element order is declaration order, which the firing rule uses to break ties.
 */
public record PetriNet(String name, Optional<String> description, List<Parameter> parameters,
                       List<Variable> variables, List<Place> places, List<Transition> transitions,
                       List<Arc> arcs) {
    public PetriNet {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(description, "description");
        parameters = List.copyOf(parameters);
        variables = List.copyOf(variables);
        places = List.copyOf(places);
        transitions = List.copyOf(transitions);
        arcs = List.copyOf(arcs);
    }

    public static PetriNetBuilder builder(String name) {
        return new PetriNetBuilder(name);
    }

    public Optional<Place> place(String id) {
        return places.stream().filter(p -> p.id().equals(id)).findFirst();
    }

    public Optional<Transition> transition(String id) {
        return transitions.stream().filter(t -> t.id().equals(id)).findFirst();
    }

    public Optional<Parameter> parameter(String name) {
        return parameters.stream().filter(p -> p.name().equals(name)).findFirst();
    }

    public Optional<Variable> variable(String name) {
        return variables.stream().filter(v -> v.name().equals(name)).findFirst();
    }

    public boolean hasFinalPlaces() {
        return places.stream().anyMatch(Place::isFinal);
    }
}
