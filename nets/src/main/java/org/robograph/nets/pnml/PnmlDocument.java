package org.robograph.nets.pnml;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.nets.analysis.PtNet;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.Variable;

/**
 * A PNML net as read: the P/T structure ({@link #net()}) and, when the file came from RoboGraph, the task
 * parts kept in its {@code toolspecific} blocks. {@link #toPetriNet()} makes a binary task net of it when
 * the P/T net is 1-safe-compatible.
 */
public record PnmlDocument(PtNet net, Optional<String> description, List<Parameter> parameters,
                           List<Variable> variables, Map<String, List<Action>> placeActions,
                           Map<String, TransitionParts> transitionParts, Map<String, List<Position>> arcPoints) {
    public PnmlDocument {
        parameters = List.copyOf(parameters);
        variables = List.copyOf(variables);
        placeActions = Map.copyOf(placeActions);
        transitionParts = Map.copyOf(transitionParts);
        arcPoints = Map.copyOf(arcPoints);
    }

    /** A transition's RoboGraph parts. */
    public record TransitionParts(int priority, Optional<Trigger> trigger, Optional<Expr> guard, List<Action> actions) {
        public static final TransitionParts NONE = new TransitionParts(0, Optional.empty(), Optional.empty(), List.of());

        public TransitionParts {
            actions = List.copyOf(actions);
        }
    }

    /**
     * The binary task net: places marked when their initial marking is 1. Throws {@link PnmlException}
     * listing every arc weight other than 1 and every initial marking above 1.
     */
    public PetriNet toPetriNet() {
        List<String> problems = new ArrayList<>(net.structuralProblems());
        problems.addAll(net.binaryIncompatibilities());
        if (!problems.isEmpty()) {
            problems.add("such a net has no binary reading; analyze it with --semantics pt");
            throw new PnmlException(net.id(), problems);
        }
        var b = PetriNet.builder(net.name());
        description.ifPresent(b::description);
        parameters.forEach(b::parameter);
        variables.forEach(b::variable);
        for (PtNet.Place p : net.places()) {
            b.place(new Place(p.id(), p.name(), p.initial() == 1, p.isFinal(), p.position(),
                    placeActions.getOrDefault(p.id(), List.of())));
        }
        for (PtNet.Transition t : net.transitions()) {
            TransitionParts parts = transitionParts.getOrDefault(t.id(), TransitionParts.NONE);
            b.transition(new Transition(t.id(), t.name(), t.position(), parts.priority(), parts.trigger(),
                    parts.guard(), parts.actions()));
        }
        for (PtNet.Arc a : net.arcs()) {
            b.arc(new Arc(Optional.of(a.id()), a.source(), a.target(), a.kind(), arcPoints.getOrDefault(a.id(), List.of())));
        }
        return b.build();
    }
}
