package org.robograph.nets.pnml;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import javax.xml.stream.XMLStreamException;
import org.robograph.nets.analysis.PtNet;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.Variable;

/**
 * Reads the first net of a PNML document of type {@code ptnet} (2009 grammar): places with names,
 * initial markings and positions, transitions, arcs with inscriptions (default 1), nested pages and
 * reference nodes; RoboGraph's {@code toolspecific} parts when present. Other tools' toolspecific blocks
 * are ignored. The XML parser refuses DTDs and entities.
 */
public final class PnmlReader {
    private PnmlReader() {
    }

    public static PnmlDocument read(Path file) {
        try (InputStream in = Files.newInputStream(file)) {
            return read(in, file.toString());
        } catch (IOException e) {
            throw new PnmlException(file.toString(), "cannot read: " + e.getMessage(), e);
        }
    }

    public static PnmlDocument read(InputStream in, String source) {
        XmlElement root;
        try {
            root = XmlElement.parse(in);
        } catch (XMLStreamException e) {
            throw new PnmlException(source, "not well-formed or refused XML: " + e.getMessage(), e);
        }
        return new PnmlReader.Session(source).document(root);
    }

    private static final class Session {
        private final String source;
        private final List<String> problems = new ArrayList<>();
        private final List<PtNet.Place> places = new ArrayList<>();
        private final List<PtNet.Transition> transitions = new ArrayList<>();
        private final List<XmlElement> arcs = new ArrayList<>();
        private final Map<String, String> references = new HashMap<>();
        private final Map<String, List<Action>> placeActions = new HashMap<>();
        private final Map<String, PnmlDocument.TransitionParts> transitionParts = new HashMap<>();
        private final Map<String, List<Position>> arcPoints = new HashMap<>();

        Session(String source) {
            this.source = source;
        }

        PnmlDocument document(XmlElement root) {
            if (!root.name.equals("pnml")) {
                throw new PnmlException(source, List.of("root element is <" + root.name + ">, not <pnml>"));
            }
            XmlElement net = root.child("net").orElseThrow(
                    () -> new PnmlException(source, List.of("no <net> in the document")));
            String type = net.attr("type").orElse("");
            if (!type.isEmpty() && !type.endsWith("/ptnet")) {
                throw new PnmlException(source, List.of("net type '" + type
                        + "' is not supported; only P/T nets (…/grammar/ptnet) are"));
            }
            String id = net.attr("id").orElse("net");
            String name = net.label("name").orElse(id);
            collect(net, 0);
            Optional<XmlElement> tool = ToolSpecific.find(net);
            Optional<String> description = tool.flatMap(t -> t.child("description")).map(XmlElement::textContent);
            List<Parameter> parameters = new ArrayList<>();
            List<Variable> variables = new ArrayList<>();
            tool.ifPresent(t -> {
                for (XmlElement p : t.child("parameters").map(x -> x.children("param")).orElse(List.of())) {
                    parameters.add(new Parameter(ToolSpecific.required(p, "name", problems),
                            ToolSpecific.type(p, problems), p.attr("default").map(Expr::of)));
                }
                for (XmlElement v : t.child("variables").map(x -> x.children("var")).orElse(List.of())) {
                    variables.add(new Variable(ToolSpecific.required(v, "name", problems),
                            ToolSpecific.type(v, problems), v.attr("initial").map(Expr::of)));
                }
            });
            List<PtNet.Arc> ptArcs = new ArrayList<>();
            int n = 0;
            for (XmlElement a : arcs) {
                ptArcs.add(arc(a, n++));
            }
            PtNet pt = new PtNet(id, name, places, transitions, ptArcs, tool.isPresent());
            problems.addAll(pt.structuralProblems());
            if (!problems.isEmpty()) {
                throw new PnmlException(source, problems);
            }
            return new PnmlDocument(pt, description, parameters, variables, placeActions, transitionParts, arcPoints);
        }

        private void collect(XmlElement container, int depth) {
            for (XmlElement e : container.children) {
                switch (e.name) {
                    case "page" -> collect(e, depth + 1);
                    case "place" -> place(e);
                    case "transition" -> transition(e);
                    case "arc" -> arcs.add(e);
                    case "referencePlace", "referenceTransition" ->
                            references.put(ToolSpecific.required(e, "id", problems), ToolSpecific.required(e, "ref", problems));
                    default -> {
                    }
                }
            }
        }

        private String resolve(String id) {
            String cur = id;
            for (int i = 0; i < 64 && references.containsKey(cur); i++) {
                cur = references.get(cur);
            }
            return cur;
        }

        private void place(XmlElement e) {
            String id = ToolSpecific.required(e, "id", problems);
            long initial = e.label("initialMarking").map(t -> number(t, e, "initial marking")).orElse(0L);
            if (initial < 0) {
                problems.add("line " + e.line + ": place '" + id + "' has a negative initial marking " + initial);
            }
            Optional<XmlElement> tool = ToolSpecific.find(e);
            boolean isFinal = tool.flatMap(t -> t.child("final")).isPresent();
            places.add(new PtNet.Place(id, e.label("name").orElse(id), Math.max(0, initial), isFinal, position(e)));
            tool.ifPresent(t -> placeActions.put(id, actions(t)));
        }

        private void transition(XmlElement e) {
            String id = ToolSpecific.required(e, "id", problems);
            transitions.add(new PtNet.Transition(id, e.label("name").orElse(id), position(e)));
            ToolSpecific.find(e).ifPresent(t -> {
                int priority = t.child("priority").flatMap(p -> p.attr("value"))
                        .map(v -> (int) number(v, t, "priority")).orElse(0);
                Optional<Trigger> trigger = t.child("on").flatMap(on -> ToolSpecific.readTrigger(on, problems));
                Optional<Expr> guard = t.child("guard").map(g -> Expr.of(g.textContent().trim()));
                transitionParts.put(id, new PnmlDocument.TransitionParts(priority, trigger, guard, actions(t)));
            });
        }

        private PtNet.Arc arc(XmlElement e, int n) {
            String id = e.attr("id").orElse("arc" + n);
            long weight = e.label("inscription").map(t -> number(t, e, "inscription")).orElse(1L);
            if (weight < 1) {
                problems.add("line " + e.line + ": arc '" + id + "' has inscription " + weight + "; weights are positive");
                weight = 1;
            }
            ArcKind kind = ArcKind.NORMAL;
            Optional<XmlElement> tool = ToolSpecific.find(e);
            if (tool.isPresent()) {
                Optional<String> k = tool.get().child("kind").flatMap(x -> x.attr("value"));
                if (k.isPresent()) {
                    kind = ArcKind.fromXmlName(k.get()).orElseGet(() -> {
                        problems.add("line " + e.line + ": unknown arc kind '" + k.get() + "'");
                        return ArcKind.NORMAL;
                    });
                }
                List<Position> points = new ArrayList<>();
                for (XmlElement p : tool.get().children("point")) {
                    points.add(new Position(coordinate(p, "x"), coordinate(p, "y")));
                }
                if (!points.isEmpty()) {
                    arcPoints.put(id, points);
                }
            } else {
                // another tool's bend points, in standard PNML graphics
                List<Position> points = new ArrayList<>();
                for (XmlElement p : e.child("graphics").map(g -> g.children("position")).orElse(List.of())) {
                    points.add(new Position(coordinate(p, "x"), coordinate(p, "y")));
                }
                if (!points.isEmpty()) {
                    arcPoints.put(id, points);
                }
            }
            return new PtNet.Arc(id, resolve(ToolSpecific.required(e, "source", problems)),
                    resolve(ToolSpecific.required(e, "target", problems)), weight, kind);
        }

        private List<Action> actions(XmlElement tool) {
            List<Action> out = new ArrayList<>();
            for (XmlElement c : tool.children) {
                if (ToolSpecific.isAction(c)) {
                    out.add(ToolSpecific.readAction(c, problems));
                }
            }
            return out;
        }

        private Optional<Position> position(XmlElement e) {
            return e.child("graphics").flatMap(g -> g.child("position"))
                    .map(p -> new Position(coordinate(p, "x"), coordinate(p, "y")));
        }

        private double coordinate(XmlElement p, String axis) {
            String v = p.attr(axis).orElse("0");
            try {
                return Double.parseDouble(v.trim());
            } catch (NumberFormatException ex) {
                problems.add("line " + p.line + ": coordinate " + axis + "='" + v + "' is not a number");
                return 0;
            }
        }

        private long number(String text, XmlElement where, String what) {
            try {
                return Long.parseLong(text.trim());
            } catch (NumberFormatException ex) {
                problems.add("line " + where.line + ": " + what + " '" + text + "' is not an integer");
                return 0;
            }
        }
    }
}
