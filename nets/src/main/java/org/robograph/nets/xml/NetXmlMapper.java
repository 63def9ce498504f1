package org.robograph.nets.xml;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.regex.Pattern;

import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;
import org.robograph.nets.validation.ElementRef;

/**
 * Maps the element tree of a net file onto the model, reporting every structural problem (unknown or
 * misplaced elements and attributes, missing required attributes, bad literals) at the element it is
 * about, and keeping where each net element starts so that semantic problems can be located too.
 * Elements that lack what identifies them are left out of the net; the rest is kept for validation.
 */
final class NetXmlMapper {
    private static final Pattern DECIMAL = Pattern.compile("[+-]?(\\d+(\\.\\d*)?|\\.\\d+)([eE][+-]?\\d+)?");
    private static final Pattern INTEGER = Pattern.compile("[+-]?\\d{1,10}");
    private static final Set<String> ACTIONS = Set.of("publish", "set", "start-timer", "stop-timer", "run", "cancel", "log");

    /** A structural problem at an element's start. */
    record Located(int line, int column, String message) {
    }

    private final List<Located> problems = new ArrayList<>();
    private final Map<ElementRef, List<XmlNode>> elements = new HashMap<>();
    private XmlNode root;

    List<Located> problems() {
        return problems;
    }

    /** Where the {@code occurrence}-th element with this reference starts; the net element when unknown. */
    XmlNode locate(ElementRef ref, int occurrence) {
        List<XmlNode> nodes = elements.get(ref);
        if (nodes == null || nodes.isEmpty()) {
            return root;
        }
        return nodes.get(Math.min(occurrence, nodes.size() - 1));
    }

    PetriNet map(XmlNode net) {
        root = net;
        attributes(net, net.describe(), Set.of("name"));
        String name = required(net, "net", "name").orElse("");
        String who = "net '" + name + "'";
        elements.computeIfAbsent(ElementRef.net(name), k -> new ArrayList<>()).add(net);
        noText(net, who);
        Optional<String> description = Optional.empty();
        List<Parameter> parameters = new ArrayList<>();
        List<Variable> variables = new ArrayList<>();
        List<Place> places = new ArrayList<>();
        List<Transition> transitions = new ArrayList<>();
        List<Arc> arcs = new ArrayList<>();
        Map<String, XmlNode> sections = new HashMap<>();
        for (XmlNode section : net.children) {
            if (!isOurs(section) || !Set.of("description", "parameters", "variables", "places", "transitions", "arcs")
                    .contains(section.name)) {
                unknownElement(section, who);
                continue;
            }
            if (sections.putIfAbsent(section.name, section) != null) {
                problem(section, who + ": duplicate section '" + section.name + "'");
                continue;
            }
            switch (section.name) {
                case "description" -> description = Optional.of(text(section, "description"));
                case "parameters" -> children(section, "param", who).forEach(n -> parameter(n).ifPresent(parameters::add));
                case "variables" -> children(section, "var", who).forEach(n -> variable(n).ifPresent(variables::add));
                case "places" -> children(section, "place", who).forEach(n -> place(n).ifPresent(places::add));
                case "transitions" -> children(section, "transition", who)
                        .forEach(n -> transition(n).ifPresent(transitions::add));
                default -> children(section, "arc", who).forEach(n -> arc(n).ifPresent(arcs::add));
            }
        }
        return new PetriNet(name, description, parameters, variables, places, transitions, arcs);
    }

    private List<XmlNode> children(XmlNode section, String childName, String who) {
        attributes(section, section.name, Set.of());
        noText(section, section.name);
        List<XmlNode> out = new ArrayList<>();
        for (XmlNode child : section.children) {
            if (isOurs(child) && child.name.equals(childName)) {
                out.add(child);
            } else {
                unknownElement(child, section.name);
            }
        }
        return out;
    }

    private Optional<Parameter> parameter(XmlNode n) {
        attributes(n, n.describe(), Set.of("name", "type", "default"));
        noChildren(n, "param");
        Optional<String> name = required(n, n.describe(), "name");
        if (name.isEmpty()) {
            return Optional.empty();
        }
        String who = "parameter '" + name.get() + "'";
        elements.computeIfAbsent(ElementRef.parameter(name.get()), k -> new ArrayList<>()).add(n);
        ValueType type = valueType(n, who);
        return Optional.of(new Parameter(name.get(), type, expr(n, "default")));
    }

    private Optional<Variable> variable(XmlNode n) {
        attributes(n, n.describe(), Set.of("name", "type", "initial"));
        noChildren(n, "var");
        Optional<String> name = required(n, n.describe(), "name");
        if (name.isEmpty()) {
            return Optional.empty();
        }
        String who = "variable '" + name.get() + "'";
        elements.computeIfAbsent(ElementRef.variable(name.get()), k -> new ArrayList<>()).add(n);
        ValueType type = valueType(n, who);
        return Optional.of(new Variable(name.get(), type, expr(n, "initial")));
    }

    private ValueType valueType(XmlNode n, String who) {
        Optional<String> type = required(n, who, "type");
        if (type.isEmpty()) {
            return ValueType.ANY;
        }
        Optional<ValueType> parsed = ValueType.fromXmlName(type.get());
        if (parsed.isEmpty()) {
            problem(n, who + ": unknown type '" + type.get() + "' (number, integer, string, boolean, list, map, any)");
        }
        return parsed.orElse(ValueType.ANY);
    }

    private Optional<Place> place(XmlNode n) {
        attributes(n, n.describe(), Set.of("id", "name", "marked", "final", "x", "y"));
        noText(n, "place");
        Optional<String> id = required(n, n.describe(), "id");
        if (id.isEmpty()) {
            return Optional.empty();
        }
        String who = "place '" + id.get() + "'";
        elements.computeIfAbsent(ElementRef.place(id.get()), k -> new ArrayList<>()).add(n);
        boolean marked = bool(n, who, "marked");
        boolean isFinal = bool(n, who, "final");
        Optional<Position> position = position(n, who);
        List<Action> actions = new ArrayList<>();
        for (XmlNode child : n.children) {
            if (isOurs(child) && ACTIONS.contains(child.name)) {
                action(child, who).ifPresent(actions::add);
            } else {
                unknownElement(child, who);
            }
        }
        return Optional.of(new Place(id.get(), n.attributes.getOrDefault("name", id.get()), marked, isFinal,
                position, actions));
    }

    private Optional<Transition> transition(XmlNode n) {
        attributes(n, n.describe(), Set.of("id", "name", "x", "y", "priority"));
        noText(n, "transition");
        Optional<String> id = required(n, n.describe(), "id");
        if (id.isEmpty()) {
            return Optional.empty();
        }
        String who = "transition '" + id.get() + "'";
        elements.computeIfAbsent(ElementRef.transition(id.get()), k -> new ArrayList<>()).add(n);
        Optional<Position> position = position(n, who);
        int priority = 0;
        String p = n.attributes.get("priority");
        if (p != null) {
            if (INTEGER.matcher(p).matches() && Long.parseLong(p) == (int) Long.parseLong(p)) {
                priority = Integer.parseInt(p);
            } else {
                problem(n, who + ": priority '" + p + "' is not an integer");
            }
        }
        Optional<Trigger> trigger = Optional.empty();
        Optional<Expr> guard = Optional.empty();
        boolean triggerSeen = false;
        boolean guardSeen = false;
        List<Action> actions = new ArrayList<>();
        for (XmlNode child : n.children) {
            if (!isOurs(child)) {
                unknownElement(child, who);
            } else if (child.name.equals("on")) {
                if (triggerSeen) {
                    problem(child, who + " has two triggers (at most one 'on')");
                } else if (guardSeen || !actions.isEmpty()) {
                    problem(child, who + ": 'on' must come first, before the guard and the actions");
                }
                Optional<Trigger> t = trigger(child, who);
                if (!triggerSeen) {
                    trigger = t;
                }
                triggerSeen = true;
            } else if (child.name.equals("guard")) {
                if (guardSeen) {
                    problem(child, who + " has two guards (at most one 'guard')");
                } else {
                    if (!actions.isEmpty()) {
                        problem(child, who + ": 'guard' must come before the actions");
                    }
                    guard = Optional.of(Expr.of(text(child, who + ": guard")));
                }
                guardSeen = true;
            } else if (ACTIONS.contains(child.name)) {
                action(child, who).ifPresent(actions::add);
            } else {
                unknownElement(child, who);
            }
        }
        return Optional.of(new Transition(id.get(), n.attributes.getOrDefault("name", id.get()), position, priority,
                trigger, guard, actions));
    }

    private Optional<Trigger> trigger(XmlNode n, String who) {
        attributes(n, who + ": on", Set.of("type", "from", "timer"));
        noChildren(n, who + ": on");
        String type = n.attributes.get("type");
        String timer = n.attributes.get("timer");
        String from = n.attributes.get("from");
        if (type != null && timer != null) {
            problem(n, who + ": 'on' has both type and timer (one trigger each)");
            return Optional.empty();
        }
        if (type == null && timer == null) {
            problem(n, who + ": 'on' needs a type (message) or a timer attribute");
            return Optional.empty();
        }
        if (timer != null) {
            if (from != null) {
                problem(n, who + ": 'on timer' takes no from attribute");
            }
            return Optional.of(new Trigger.OnTimer(timer));
        }
        return Optional.of(new Trigger.OnMessage(type, Optional.ofNullable(from)));
    }

    private Optional<Action> action(XmlNode n, String owner) {
        String who = owner + ": " + n.name;
        switch (n.name) {
            case "publish" -> {
                attributes(n, who, Set.of("type", "to"));
                noText(n, who);
                Optional<String> type = required(n, who, "type");
                who = owner + ": publish '" + type.orElse("") + "'";
                List<NamedExpr> fields = new ArrayList<>();
                Optional<Expr> data = Optional.empty();
                for (XmlNode child : n.children) {
                    if (isOurs(child) && child.name.equals("field")) {
                        if (data.isPresent()) {
                            problem(child, who + " has both fields and data (use one)");
                        } else {
                            named(child, who + " field").ifPresent(fields::add);
                        }
                    } else if (isOurs(child) && child.name.equals("data")) {
                        if (data.isPresent()) {
                            problem(child, who + " has two data elements");
                        } else if (!fields.isEmpty()) {
                            problem(child, who + " has both fields and data (use one)");
                        } else {
                            attributes(child, who + " data", Set.of());
                            data = Optional.of(Expr.of(text(child, who + " data")));
                        }
                    } else {
                        unknownElement(child, who);
                    }
                }
                if (type.isEmpty()) {
                    return Optional.empty();
                }
                return Optional.of(new Action.Publish(type.get(), expr(n, "to"), fields, data));
            }
            case "set" -> {
                attributes(n, who, Set.of("var"));
                Optional<String> var = required(n, who, "var");
                String value = text(n, who);
                return var.map(v -> new Action.SetVariable(v, Expr.of(value)));
            }
            case "start-timer" -> {
                attributes(n, who, Set.of("name", "seconds"));
                noChildren(n, who);
                Optional<String> name = required(n, who, "name");
                Optional<String> seconds = required(n, who, "seconds");
                if (name.isEmpty() || seconds.isEmpty()) {
                    return Optional.empty();
                }
                return Optional.of(new Action.StartTimer(name.get(), Expr.of(seconds.get().strip())));
            }
            case "stop-timer" -> {
                attributes(n, who, Set.of("name"));
                noChildren(n, who);
                return required(n, who, "name").map(Action.StopTimer::new);
            }
            case "run" -> {
                attributes(n, who, Set.of("net", "id", "to", "mode", "priority"));
                noText(n, who);
                Optional<String> net = required(n, who, "net");
                who = owner + ": run '" + net.orElse("") + "'";
                Optional<RunMode> mode = Optional.empty();
                String m = n.attributes.get("mode");
                if (m != null) {
                    mode = RunMode.fromXmlName(m);
                    if (mode.isEmpty()) {
                        problem(n, who + ": mode '" + m + "' is not serial or parallel");
                    }
                }
                List<NamedExpr> args = new ArrayList<>();
                for (XmlNode child : n.children) {
                    if (isOurs(child) && child.name.equals("arg")) {
                        named(child, who + " arg").ifPresent(args::add);
                    } else {
                        unknownElement(child, who);
                    }
                }
                if (net.isEmpty()) {
                    return Optional.empty();
                }
                return Optional.of(new Action.RunNet(net.get(), expr(n, "id"), expr(n, "to"), mode,
                        expr(n, "priority"), args));
            }
            case "cancel" -> {
                attributes(n, who, Set.of("id"));
                noChildren(n, who);
                return required(n, who, "id").map(id -> new Action.CancelNet(Expr.of(id.strip())));
            }
            default -> {
                attributes(n, who, Set.of());
                return Optional.of(new Action.LogMessage(Expr.of(text(n, who))));
            }
        }
    }

    private Optional<NamedExpr> named(XmlNode n, String who) {
        attributes(n, who, Set.of("name"));
        Optional<String> name = required(n, who, "name");
        String value = text(n, who + " '" + name.orElse("") + "'");
        return name.map(v -> new NamedExpr(v, Expr.of(value)));
    }

    private Optional<Arc> arc(XmlNode n) {
        attributes(n, n.describe(), Set.of("id", "from", "to", "kind"));
        noText(n, "arc");
        Optional<String> id = Optional.ofNullable(n.attributes.get("id"));
        Optional<String> from = required(n, id.map(i -> "arc '" + i + "'").orElse("arc"), "from");
        Optional<String> to = required(n, id.map(i -> "arc '" + i + "'").orElse("arc"), "to");
        if (from.isEmpty() || to.isEmpty()) {
            return Optional.empty();
        }
        String label = id.orElse(from.get() + "->" + to.get());
        String who = "arc '" + label + "'";
        elements.computeIfAbsent(ElementRef.arc(label), k -> new ArrayList<>()).add(n);
        ArcKind kind = ArcKind.NORMAL;
        String k = n.attributes.get("kind");
        if (k != null) {
            Optional<ArcKind> parsed = ArcKind.fromXmlName(k);
            if (parsed.isEmpty()) {
                problem(n, who + ": kind '" + k + "' is not normal, read or inhibitor");
            }
            kind = parsed.orElse(ArcKind.NORMAL);
        }
        List<Position> points = new ArrayList<>();
        for (XmlNode child : n.children) {
            if (isOurs(child) && child.name.equals("point")) {
                attributes(child, who + ": point", Set.of("x", "y"));
                noChildren(child, who + ": point");
                Optional<String> x = required(child, who + ": point", "x");
                Optional<String> y = required(child, who + ": point", "y");
                if (x.isPresent() && y.isPresent()) {
                    Optional<Double> px = number(child, who + ": point", "x", x.get());
                    Optional<Double> py = number(child, who + ": point", "y", y.get());
                    if (px.isPresent() && py.isPresent()) {
                        points.add(new Position(px.get(), py.get()));
                    }
                }
            } else {
                unknownElement(child, who);
            }
        }
        return Optional.of(new Arc(id, from.get(), to.get(), kind, points));
    }

    private Optional<Position> position(XmlNode n, String who) {
        String x = n.attributes.get("x");
        String y = n.attributes.get("y");
        if (x == null && y == null) {
            return Optional.empty();
        }
        if (x == null || y == null) {
            problem(n, who + ": " + (x == null ? "y without x" : "x without y") + " (give both or neither)");
            return Optional.empty();
        }
        Optional<Double> px = number(n, who, "x", x);
        Optional<Double> py = number(n, who, "y", y);
        return px.isPresent() && py.isPresent() ? Optional.of(new Position(px.get(), py.get())) : Optional.empty();
    }

    private Optional<Double> number(XmlNode n, String who, String attribute, String value) {
        String v = value.strip();
        if (DECIMAL.matcher(v).matches()) {
            double d = Double.parseDouble(v);
            if (Double.isFinite(d)) {
                return Optional.of(d);
            }
        }
        problem(n, who + ": " + attribute + " '" + value + "' is not a number");
        return Optional.empty();
    }

    private boolean bool(XmlNode n, String who, String attribute) {
        String v = n.attributes.get(attribute);
        if (v == null) {
            return false;
        }
        switch (v.strip()) {
            case "true", "1" -> {
                return true;
            }
            case "false", "0" -> {
                return false;
            }
            default -> {
                problem(n, who + ": " + attribute + " '" + v + "' is not true or false");
                return false;
            }
        }
    }

    private static Optional<Expr> expr(XmlNode n, String attribute) {
        return Optional.ofNullable(n.attributes.get(attribute)).map(s -> Expr.of(s.strip()));
    }

    private Optional<String> required(XmlNode n, String who, String attribute) {
        String v = n.attributes.get(attribute);
        if (v == null) {
            problem(n, who + ": missing required attribute '" + attribute + "'");
        }
        return Optional.ofNullable(v);
    }

    private void attributes(XmlNode n, String who, Set<String> allowed) {
        for (String a : n.attributes.keySet()) {
            if (!allowed.contains(a)) {
                problem(n, who + ": unknown attribute '" + a + "'"
                        + (allowed.isEmpty() ? " (" + n.name + " takes none)" : " (allowed: " + String.join(", ", sorted(allowed)) + ")"));
            }
        }
        for (String a : n.foreignAttributes) {
            problem(n, who + ": unknown attribute '" + a + "'");
        }
    }

    private static List<String> sorted(Set<String> names) {
        return names.stream().sorted().toList();
    }

    /** Text content of an expression or description element, without surrounding white space. */
    private String text(XmlNode n, String who) {
        noChildren(n, who);
        return n.text().strip();
    }

    private void noChildren(XmlNode n, String who) {
        for (XmlNode child : n.children) {
            problem(child, who + ": unexpected element '" + child.name + "' (" + n.name + " has no child elements)");
        }
    }

    private void noText(XmlNode n, String who) {
        String text = n.text().strip();
        if (!text.isEmpty()) {
            problem(n, who + ": unexpected text '" + abbreviate(text) + "'");
        }
    }

    private static String abbreviate(String text) {
        String oneLine = text.replaceAll("\\s+", " ");
        return oneLine.length() <= 30 ? oneLine : oneLine.substring(0, 27) + "...";
    }

    private void unknownElement(XmlNode n, String who) {
        String name = isOurs(n) ? n.name : "{" + n.namespace + "}" + n.name;
        problem(n, "unknown element '" + name + "' in " + who);
    }

    private static boolean isOurs(XmlNode n) {
        return n.namespace.equals(SecureXml.NAMESPACE);
    }

    private void problem(XmlNode n, String message) {
        problems.add(new Located(n.line, n.column, message));
    }
}
