package org.robograph.nets.model;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;

/**
 * Fluent construction of a {@link PetriNet}, mainly for code and tests. {@link #build()} returns the
 * net as declared; validation is {@code org.robograph.nets.validation.NetValidator}'s job, so a
 * builder can also make the broken nets that tests need.
 */
public final class PetriNetBuilder {
    private final String name;
    private Optional<String> description = Optional.empty();
    private final List<Parameter> parameters = new ArrayList<>();
    private final List<Variable> variables = new ArrayList<>();
    private final List<Place> places = new ArrayList<>();
    private final List<Transition> transitions = new ArrayList<>();
    private final List<Arc> arcs = new ArrayList<>();

    PetriNetBuilder(String name) {
        this.name = name;
    }

    public PetriNetBuilder description(String text) {
        this.description = Optional.ofNullable(text);
        return this;
    }

    public PetriNetBuilder parameter(Parameter parameter) {
        parameters.add(parameter);
        return this;
    }

    public PetriNetBuilder variable(Variable variable) {
        variables.add(variable);
        return this;
    }

    public PetriNetBuilder place(Place place) {
        places.add(place);
        return this;
    }

    /** An unmarked, non-final place without position or actions. */
    public PetriNetBuilder place(String id, Action... actions) {
        return place(new Place(id, id, false, false, Optional.empty(), Arrays.asList(actions)));
    }

    public PetriNetBuilder markedPlace(String id, Action... actions) {
        return place(new Place(id, id, true, false, Optional.empty(), Arrays.asList(actions)));
    }

    public PetriNetBuilder finalPlace(String id, Action... actions) {
        return place(new Place(id, id, false, true, Optional.empty(), Arrays.asList(actions)));
    }

    public PetriNetBuilder transition(Transition transition) {
        transitions.add(transition);
        return this;
    }

    /** An immediate transition without guard. */
    public PetriNetBuilder transition(String id, Action... actions) {
        return transition(new Transition(id, id, Optional.empty(), 0, Optional.empty(), Optional.empty(),
                Arrays.asList(actions)));
    }

    public PetriNetBuilder transition(String id, Trigger trigger, String guard, Action... actions) {
        return transition(new Transition(id, id, Optional.empty(), 0, Optional.ofNullable(trigger),
                Optional.ofNullable(guard).map(Expr::of), Arrays.asList(actions)));
    }

    public PetriNetBuilder arc(Arc arc) {
        arcs.add(arc);
        return this;
    }

    public PetriNetBuilder arc(String from, String to) {
        return arc(Arc.of(from, to));
    }

    public PetriNetBuilder arc(String from, String to, ArcKind kind) {
        return arc(Arc.of(from, to, kind));
    }

    /** Arcs {@code from -> t -> to} for each consecutive pair: {@code chain("p1","t1","p2")}. */
    public PetriNetBuilder chain(String... ids) {
        for (int i = 0; i + 1 < ids.length; i++) {
            arc(ids[i], ids[i + 1]);
        }
        return this;
    }

    public PetriNet build() {
        return new PetriNet(name, description, parameters, variables, places, transitions, arcs);
    }
}
