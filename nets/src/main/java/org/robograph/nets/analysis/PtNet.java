package org.robograph.nets.analysis;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Position;

/**
 * A place/transition net with integer markings and arc weights, as PNML describes one. Binary task nets
 * are the special case "weights 1, markings at most 1"; nets from other tools (the Model Checking Contest)
 * are general. Immutable; element order is declaration order.
 *
 * @param taskNet whether the net follows NET-FORMAT.md's ending rule (clause 6): true for nets that came
 *                from RoboGraph; a plain P/T net has no notion of a proper ending
 */
public record PtNet(String id, String name, List<Place> places, List<Transition> transitions, List<Arc> arcs,
                    boolean taskNet) {
    public PtNet {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(name, "name");
        places = List.copyOf(places);
        transitions = List.copyOf(transitions);
        arcs = List.copyOf(arcs);
    }

    /** A place with its initial token count; {@code isFinal} only matters for task nets. */
    public record Place(String id, String name, long initial, boolean isFinal, Optional<Position> position) {
        public Place {
            Objects.requireNonNull(id, "id");
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(position, "position");
            if (initial < 0) {
                throw new IllegalArgumentException("place '" + id + "' has a negative initial marking " + initial);
            }
        }
    }

    public record Transition(String id, String name, Optional<Position> position) {
        public Transition {
            Objects.requireNonNull(id, "id");
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(position, "position");
        }
    }

    /** An arc from {@code source} to {@code target} with a positive weight (its inscription). */
    public record Arc(String id, String source, String target, long weight, ArcKind kind) {
        public Arc {
            Objects.requireNonNull(id, "id");
            Objects.requireNonNull(source, "source");
            Objects.requireNonNull(target, "target");
            Objects.requireNonNull(kind, "kind");
            if (weight < 1) {
                throw new IllegalArgumentException("arc '" + id + "' has weight " + weight + "; weights are positive");
            }
        }
    }

    /** The P/T reading of a binary task net: weights 1, initial markings 0 or 1, final places kept. */
    public static PtNet of(PetriNet net) {
        List<Place> places = new ArrayList<>();
        for (org.robograph.nets.model.Place p : net.places()) {
            places.add(new Place(p.id(), p.name(), p.marked() ? 1 : 0, p.isFinal(), p.position()));
        }
        List<Transition> transitions = new ArrayList<>();
        for (org.robograph.nets.model.Transition t : net.transitions()) {
            transitions.add(new Transition(t.id(), t.name(), t.position()));
        }
        List<Arc> arcs = new ArrayList<>();
        int n = 0;
        for (org.robograph.nets.model.Arc a : net.arcs()) {
            arcs.add(new Arc(a.id().orElse("a" + n), a.from(), a.to(), 1, a.kind()));
            n++;
        }
        return new PtNet(net.name(), net.name(), places, transitions, arcs, true);
    }

    public int placeIndex(String id) {
        for (int i = 0; i < places.size(); i++) {
            if (places.get(i).id().equals(id)) {
                return i;
            }
        }
        return -1;
    }

    /** Why this net cannot be read as a binary net (weights 1, markings at most 1, normal out-arcs); empty when it can. */
    public List<String> binaryIncompatibilities() {
        List<String> out = new ArrayList<>();
        for (Place p : places) {
            if (p.initial() > 1) {
                out.add("place '" + p.id() + "' has initial marking " + p.initial() + " (a binary net holds at most 1)");
            }
        }
        for (Arc a : arcs) {
            if (a.weight() != 1) {
                out.add("arc '" + a.id() + "' has weight " + a.weight() + " (a binary net has weight 1 only)");
            }
        }
        return out;
    }

    /** Structural checks: unique ids, arcs joining a place and a transition, no read/inhibitor arc out of a transition. */
    public List<String> structuralProblems() {
        List<String> out = new ArrayList<>();
        Map<String, String> kinds = new HashMap<>();
        for (Place p : places) {
            if (kinds.put(p.id(), "place") != null) {
                out.add("duplicate id '" + p.id() + "'");
            }
        }
        for (Transition t : transitions) {
            if (kinds.put(t.id(), "transition") != null) {
                out.add("duplicate id '" + t.id() + "'");
            }
        }
        for (Arc a : arcs) {
            String s = kinds.get(a.source());
            String t = kinds.get(a.target());
            if (s == null || t == null) {
                out.add("arc '" + a.id() + "' refers to unknown node '" + (s == null ? a.source() : a.target()) + "'");
            } else if (s.equals(t)) {
                out.add("arc '" + a.id() + "' joins two " + s + "s");
            } else if (s.equals("transition") && a.kind() != ArcKind.NORMAL) {
                out.add("arc '" + a.id() + "' is a " + a.kind().xmlName() + " arc leaving a transition");
            }
        }
        return out;
    }
}
