package org.robograph.nets.validation;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;

import org.robograph.nets.expr.DeclaredNames;
import org.robograph.nets.expr.ExpressionEngine;
import org.robograph.nets.expr.ExpressionException;
import org.robograph.nets.expr.ExpressionProblem;
import org.robograph.nets.expr.SimpleEvaluationContext;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

/**
 * The semantic rules of NET-FORMAT.md version 1 that a net must satisfy before anyone runs or analyses
 * it: unique ids, arcs that join a place and a transition, well-formed expressions that only use
 * declared parameters and variables, defaults that match their type, timers that are started somewhere.
 * Every problem names its element; an empty list means the net is valid.
 */
public final class NetValidator {
    private static final Pattern IDENTIFIER = Pattern.compile("[A-Za-z_][A-Za-z0-9_]*");
    /** Reflective members: the sandbox refuses them when evaluating; validation refuses them up front. */
    private static final Pattern REFLECTION = Pattern.compile("\\.\\s*(getClass|class|forName|getMethods?|getDeclaredMethods?"
            + "|getFields?|getDeclaredFields?|getConstructors?|getDeclaredConstructors?|newInstance|invoke|getClassLoader"
            + "|getRuntime|exec|getModule|getProtectionDomain)\\b");

    private final PetriNet net;
    private final DeclaredNames declared;
    private final List<NetProblem> problems = new ArrayList<>();

    private NetValidator(PetriNet net) {
        this.net = net;
        this.declared = new DeclaredNames(
                net.parameters().stream().map(Parameter::name).collect(Collectors.toSet()),
                net.variables().stream().map(Variable::name).collect(Collectors.toSet()));
    }

    /** All problems of {@code net}, in declaration order; empty when it is valid. */
    public static List<NetProblem> validate(PetriNet net) {
        NetValidator v = new NetValidator(net);
        v.checkNet();
        v.checkParameters();
        v.checkVariables();
        v.checkPlaces();
        v.checkTransitions();
        v.checkArcs();
        return List.copyOf(v.problems);
    }

    /**
     * Things that are legal but probably wrong: a place that can never get a mark (not marked initially
     * and no transition outputs to it), a transition without input place (always enabled). They do not
     * make the net invalid.
     */
    public static List<NetProblem> warnings(PetriNet net) {
        Set<String> entered = new HashSet<>();
        Set<String> withInput = new HashSet<>();
        Set<String> transitionIds = net.transitions().stream().map(Transition::id).collect(Collectors.toSet());
        Set<String> placeIds = net.places().stream().map(Place::id).collect(Collectors.toSet());
        for (Arc arc : net.arcs()) {
            if (transitionIds.contains(arc.from()) && arc.kind() == ArcKind.NORMAL) {
                entered.add(arc.to());
            }
            if (placeIds.contains(arc.from()) && arc.kind() != ArcKind.INHIBITOR) {
                withInput.add(arc.to());
            }
        }
        List<NetProblem> warnings = new ArrayList<>();
        Set<String> seen = new HashSet<>();
        for (Place p : net.places()) {
            if (seen.add(p.id()) && !p.marked() && !entered.contains(p.id())) {
                warnings.add(new NetProblem(ElementRef.place(p.id()), "place '" + p.id()
                        + "' can never be marked: it is not marked initially and no transition leads to it"));
            }
        }
        seen.clear();
        for (Transition t : net.transitions()) {
            if (seen.add(t.id()) && !withInput.contains(t.id())) {
                warnings.add(new NetProblem(ElementRef.transition(t.id()), "transition '" + t.id()
                        + "' has no input place: it is always enabled"));
            }
        }
        return List.copyOf(warnings);
    }

    private void checkNet() {
        ElementRef ref = ElementRef.net(net.name());
        if (net.name().isBlank()) {
            problems.add(new NetProblem(ref, "net: name is empty"));
        }
        if (net.places().isEmpty()) {
            problems.add(new NetProblem(ref, "net '" + net.name() + "' has no place"));
        }
    }

    private void checkParameters() {
        Map<String, Integer> seen = new HashMap<>();
        for (Parameter p : net.parameters()) {
            ElementRef ref = ElementRef.parameter(p.name());
            int occurrence = next(seen, p.name());
            Element e = new Element(ref, occurrence);
            if (occurrence > 0) {
                e.problem("duplicate parameter name '" + p.name() + "'");
            }
            if (!IDENTIFIER.matcher(p.name()).matches()) {
                e.problem("name '" + p.name() + "' is not an identifier (letters, digits, _)");
            }
            p.defaultValue().ifPresent(d -> {
                if (checkExpr(e, "default", d, DeclaredNames.none())) {
                    checkConstant(e, "default", d, p.type());
                }
            });
        }
    }

    private void checkVariables() {
        Map<String, Integer> seen = new HashMap<>();
        DeclaredNames paramsOnly = new DeclaredNames(declared.params(), Set.of());
        for (Variable var : net.variables()) {
            ElementRef ref = ElementRef.variable(var.name());
            int occurrence = next(seen, var.name());
            Element e = new Element(ref, occurrence);
            if (occurrence > 0) {
                e.problem("duplicate variable name '" + var.name() + "'");
            }
            if (!IDENTIFIER.matcher(var.name()).matches()) {
                e.problem("name '" + var.name() + "' is not an identifier (letters, digits, _)");
            }
            var.initial().ifPresent(init -> {
                if (checkExpr(e, "initial", init, paramsOnly) && !init.source().contains("params")) {
                    checkConstant(e, "initial value", init, var.type());
                }
            });
        }
    }

    private void checkConstant(Element e, String what, Expr expr, ValueType type) {
        Object value;
        try {
            value = ExpressionEngine.shared().compile(expr.source()).evaluate(new SimpleEvaluationContext());
        } catch (ExpressionException ex) {
            e.problem(what + " cannot be evaluated: " + ex.getMessage());
            return;
        }
        if (!type.accepts(value)) {
            e.problem(what + " " + show(value) + " does not match type " + type.xmlName());
        }
    }

    private static String show(Object value) {
        if (value == null) {
            return "null";
        }
        if (value instanceof CharSequence s) {
            return "'" + s + "'";
        }
        return value.toString();
    }

    private void checkPlaces() {
        Map<String, Integer> seen = new HashMap<>();
        for (Place p : net.places()) {
            int occurrence = next(seen, p.id());
            Element e = new Element(ElementRef.place(p.id()), occurrence);
            checkId(e, p.id(), "place");
            if (occurrence > 0) {
                e.problem("duplicate id '" + p.id() + "'");
            }
            checkActions(e, p.actions());
        }
    }

    private void checkTransitions() {
        Set<String> placeIds = net.places().stream().map(Place::id).collect(Collectors.toSet());
        Set<String> startedTimers = startedTimers();
        Map<String, Integer> seen = new HashMap<>();
        for (Transition t : net.transitions()) {
            int occurrence = next(seen, t.id());
            Element e = new Element(ElementRef.transition(t.id()), occurrence);
            checkId(e, t.id(), "transition");
            if (occurrence > 0) {
                e.problem("duplicate id '" + t.id() + "'");
            } else if (placeIds.contains(t.id())) {
                e.problem("duplicate id '" + t.id() + "' (also a place)");
            }
            t.trigger().ifPresent(trigger -> {
                if (trigger instanceof Trigger.OnMessage m) {
                    if (m.type().isBlank()) {
                        e.problem("on: message type is empty");
                    }
                    if (m.from().isPresent() && m.from().get().isBlank()) {
                        e.problem("on: sender pattern is empty");
                    }
                } else if (trigger instanceof Trigger.OnTimer timer && !startedTimers.contains(timer.name())) {
                    e.problem("on timer '" + timer.name() + "': timer is never started (no start-timer '"
                            + timer.name() + "' in the net)");
                }
            });
            t.guard().ifPresent(g -> checkExpr(e, "guard", g, declared));
            checkActions(e, t.actions());
        }
    }

    private void checkId(Element e, String id, String kind) {
        if (id.isBlank()) {
            e.problem(kind + " id is empty");
        }
    }

    private Set<String> startedTimers() {
        Set<String> names = new HashSet<>();
        net.places().forEach(p -> collectTimers(p.actions(), names));
        net.transitions().forEach(t -> collectTimers(t.actions(), names));
        return names;
    }

    private static void collectTimers(List<Action> actions, Set<String> names) {
        for (Action a : actions) {
            if (a instanceof Action.StartTimer s) {
                names.add(s.name());
            }
        }
    }

    private void checkActions(Element e, List<Action> actions) {
        for (Action action : actions) {
            if (action instanceof Action.Publish p) {
                String what = "publish '" + p.type() + "'";
                if (p.type().isBlank()) {
                    e.problem("publish: message type is empty");
                }
                p.to().ifPresent(to -> checkExpr(e, what + " to", to, declared));
                checkNamed(e, what, "field", p.fields());
                p.data().ifPresent(d -> checkExpr(e, what + " data", d, declared));
                if (p.data().isPresent() && !p.fields().isEmpty()) {
                    e.problem(what + " has both fields and data (use one)");
                }
            } else if (action instanceof Action.SetVariable s) {
                if (!declared.vars().contains(s.variable())) {
                    e.problem("set '" + s.variable() + "': undeclared variable '" + s.variable() + "'");
                }
                checkExpr(e, "set '" + s.variable() + "'", s.value(), declared);
            } else if (action instanceof Action.StartTimer s) {
                if (s.name().isBlank()) {
                    e.problem("start-timer: timer name is empty");
                }
                checkExpr(e, "start-timer '" + s.name() + "' seconds", s.seconds(), declared);
            } else if (action instanceof Action.StopTimer s) {
                if (s.name().isBlank()) {
                    e.problem("stop-timer: timer name is empty");
                }
            } else if (action instanceof Action.RunNet r) {
                String what = "run '" + r.net() + "'";
                if (r.net().isBlank()) {
                    e.problem("run: net name is empty");
                }
                r.id().ifPresent(x -> checkExpr(e, what + " id", x, declared));
                r.to().ifPresent(x -> checkExpr(e, what + " to", x, declared));
                r.priority().ifPresent(x -> checkExpr(e, what + " priority", x, declared));
                checkNamed(e, what, "arg", r.args());
            } else if (action instanceof Action.CancelNet c) {
                checkExpr(e, "cancel id", c.id(), declared);
            } else if (action instanceof Action.LogMessage l) {
                checkExpr(e, "log", l.message(), declared);
            }
        }
    }

    private void checkNamed(Element e, String what, String kind, List<NamedExpr> items) {
        Set<String> names = new HashSet<>();
        for (NamedExpr item : items) {
            if (item.name().isBlank()) {
                e.problem(what + ": " + kind + " name is empty");
            } else if (!names.add(item.name())) {
                e.problem(what + ": duplicate " + kind + " '" + item.name() + "'");
            }
            checkExpr(e, what + " " + kind + " '" + item.name() + "'", item.value(), declared);
        }
    }

    /** Reports the problems of one expression; true when it has none. */
    private boolean checkExpr(Element e, String what, Expr expr, DeclaredNames names) {
        List<ExpressionProblem> found = new ArrayList<>(ExpressionEngine.shared().check(expr.source(), names));
        Matcher m = REFLECTION.matcher(withoutStringLiterals(expr.source()));
        while (m.find()) {
            found.add(new ExpressionProblem(m.start(1) + 1,
                    "access to Java classes is not allowed ('" + m.group(1) + "')"));
        }
        for (ExpressionProblem p : found) {
            e.problem(what + ": " + p.message() + " (column " + p.column() + ")");
        }
        return found.isEmpty();
    }

    /** The source with the contents of string literals blanked, so that columns stay where they were. */
    private static String withoutStringLiterals(String source) {
        StringBuilder b = new StringBuilder(source);
        char quote = 0;
        for (int i = 0; i < b.length(); i++) {
            char c = b.charAt(i);
            if (quote == 0) {
                if (c == '\'' || c == '"') {
                    quote = c;
                }
            } else if (c == '\\') {
                b.setCharAt(i, ' ');
                if (i + 1 < b.length()) {
                    b.setCharAt(++i, ' ');
                }
            } else if (c == quote) {
                quote = 0;
            } else {
                b.setCharAt(i, ' ');
            }
        }
        return b.toString();
    }

    private void checkArcs() {
        Set<String> places = net.places().stream().map(Place::id).collect(Collectors.toSet());
        Set<String> transitions = net.transitions().stream().map(Transition::id).collect(Collectors.toSet());
        Map<String, Integer> seenLabels = new HashMap<>();
        Map<String, Arc> seenEnds = new HashMap<>();
        for (Arc arc : net.arcs()) {
            String label = arc.label();
            int occurrence = next(seenLabels, label);
            ElementRef ref = ElementRef.arc(label);
            Element e = new Element(ref, occurrence);
            String prefix = "arc '" + label + "'";
            if (arc.id().isPresent() && occurrence > 0) {
                problems.add(new NetProblem(ref, prefix + ": duplicate arc id '" + label + "'", occurrence));
            }
            Optional<Boolean> fromPlace = kindOf(arc.from(), places, transitions);
            Optional<Boolean> toPlace = kindOf(arc.to(), places, transitions);
            if (fromPlace.isEmpty()) {
                problems.add(new NetProblem(ref, prefix + " refers to unknown " + expected(toPlace) + " '"
                        + arc.from() + "'", occurrence));
            }
            if (toPlace.isEmpty()) {
                problems.add(new NetProblem(ref, prefix + " refers to unknown " + expected(fromPlace) + " '"
                        + arc.to() + "'", occurrence));
            }
            if (fromPlace.isPresent() && toPlace.isPresent()) {
                if (fromPlace.get() && toPlace.get()) {
                    problems.add(new NetProblem(ref, prefix + " joins two places ('" + arc.from() + "' to '"
                            + arc.to() + "'); an arc joins a place and a transition", occurrence));
                } else if (!fromPlace.get() && !toPlace.get()) {
                    problems.add(new NetProblem(ref, prefix + " joins two transitions ('" + arc.from() + "' to '"
                            + arc.to() + "'); an arc joins a place and a transition", occurrence));
                } else if (arc.kind() != ArcKind.NORMAL && !fromPlace.get()) {
                    problems.add(new NetProblem(ref, prefix + ": " + (arc.kind() == ArcKind.INHIBITOR ? "an " : "a ") + arc.kind().xmlName()
                            + " arc must go from a place to a transition", occurrence));
                }
            }
            String ends = arc.from() + "\u0000" + arc.to();
            Arc earlier = seenEnds.putIfAbsent(ends, arc);
            if (earlier != null) {
                e.problem("duplicates an earlier arc from '" + arc.from() + "' to '" + arc.to() + "'");
            }
        }
    }

    /** {@code true} for a place, {@code false} for a transition, empty when unknown. */
    private static Optional<Boolean> kindOf(String id, Set<String> places, Set<String> transitions) {
        if (places.contains(id)) {
            return Optional.of(true);
        }
        if (transitions.contains(id)) {
            return Optional.of(false);
        }
        return Optional.empty();
    }

    private static String expected(Optional<Boolean> otherEndIsPlace) {
        return otherEndIsPlace.map(place -> place ? "transition" : "place").orElse("place or transition");
    }

    private static int next(Map<String, Integer> seen, String key) {
        return seen.merge(key, 1, Integer::sum) - 1;
    }

    /** The element being checked: its problems are prefixed with its name. */
    private final class Element {
        private final ElementRef ref;
        private final int occurrence;

        Element(ElementRef ref, int occurrence) {
            this.ref = ref;
            this.occurrence = occurrence;
        }

        void problem(String detail) {
            problems.add(new NetProblem(ref, ref + ": " + detail, occurrence));
        }
    }
}
