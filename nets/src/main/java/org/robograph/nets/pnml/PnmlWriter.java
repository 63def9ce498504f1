package org.robograph.nets.pnml;

import java.io.IOException;
import java.io.StringWriter;
import java.io.UncheckedIOException;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.nets.analysis.PtNet;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Position;

/**
 * Writes PNML 2009 P/T nets: one page, names, initial markings, inscriptions, positions. For a task net,
 * RoboGraph's parts go in {@code toolspecific} blocks on the net, places, transitions and arcs. Read and
 * inhibitor arcs are kept there too; a P/T tool that ignores them reads them as normal arcs.
 */
public final class PnmlWriter {
    static final String NAMESPACE = "http://www.pnml.org/version-2009/grammar/pnml";
    static final String PTNET = "http://www.pnml.org/version-2009/grammar/ptnet";

    private PnmlWriter() {
    }

    public static String write(PetriNet net) {
        Map<String, List<Action>> placeActions = new HashMap<>();
        net.places().forEach(p -> placeActions.put(p.id(), p.actions()));
        Map<String, PnmlDocument.TransitionParts> parts = new HashMap<>();
        net.transitions().forEach(t -> parts.put(t.id(),
                new PnmlDocument.TransitionParts(t.priority(), t.trigger(), t.guard(), t.actions())));
        Map<String, List<Position>> points = new HashMap<>();
        PtNet pt = PtNet.of(net);
        for (int i = 0; i < net.arcs().size(); i++) {
            points.put(pt.arcs().get(i).id(), net.arcs().get(i).points());
        }
        return write(new PnmlDocument(pt, net.description(), net.parameters(), net.variables(),
                placeActions, parts, points));
    }

    /** A plain P/T net, without RoboGraph parts unless it is a task net. */
    public static String write(PtNet net) {
        return write(new PnmlDocument(net, Optional.empty(), List.of(), List.of(), Map.of(), Map.of(), Map.of()));
    }

    public static String write(PnmlDocument doc) {
        PtNet pt = doc.net();
        boolean task = pt.taskNet();
        XmlElement root = new XmlElement("pnml").attr("xmlns", NAMESPACE);
        XmlElement net = root.add("net").attr("id", pt.id()).attr("type", PTNET);
        label(net, "name", pt.name());
        if (task) {
            XmlElement tool = net.add(ToolSpecific.block());
            doc.description().ifPresent(d -> tool.add("description").text(d));
            if (!doc.parameters().isEmpty()) {
                XmlElement ps = tool.add("parameters");
                doc.parameters().forEach(p -> ToolSpecific.writeParameter(ps, p));
            }
            if (!doc.variables().isEmpty()) {
                XmlElement vs = tool.add("variables");
                doc.variables().forEach(v -> ToolSpecific.writeVariable(vs, v));
            }
        }
        XmlElement page = net.add("page").attr("id", "page0");
        for (PtNet.Place p : pt.places()) {
            XmlElement e = page.add("place").attr("id", p.id());
            label(e, "name", p.name());
            position(e, p.position());
            if (p.initial() != 0) {
                label(e, "initialMarking", Long.toString(p.initial()));
            }
            List<Action> actions = doc.placeActions().getOrDefault(p.id(), List.of());
            if (task && (p.isFinal() || !actions.isEmpty())) {
                XmlElement tool = e.add(ToolSpecific.block());
                if (p.isFinal()) {
                    tool.add("final");
                }
                actions.forEach(a -> ToolSpecific.writeAction(tool, a));
            }
        }
        for (PtNet.Transition t : pt.transitions()) {
            XmlElement e = page.add("transition").attr("id", t.id());
            label(e, "name", t.name());
            position(e, t.position());
            PnmlDocument.TransitionParts parts = doc.transitionParts().get(t.id());
            if (task && parts != null && (parts.priority() != 0 || parts.trigger().isPresent()
                    || parts.guard().isPresent() || !parts.actions().isEmpty())) {
                XmlElement tool = e.add(ToolSpecific.block());
                if (parts.priority() != 0) {
                    tool.add("priority").attr("value", parts.priority());
                }
                parts.trigger().ifPresent(tr -> ToolSpecific.writeTrigger(tool, tr));
                parts.guard().ifPresent(g -> tool.add(ToolSpecific.expr("guard", g)));
                parts.actions().forEach(a -> ToolSpecific.writeAction(tool, a));
            }
        }
        for (PtNet.Arc a : pt.arcs()) {
            XmlElement e = page.add("arc").attr("id", a.id()).attr("source", a.source()).attr("target", a.target());
            if (a.weight() != 1) {
                label(e, "inscription", Long.toString(a.weight()));
            }
            List<Position> points = doc.arcPoints().getOrDefault(a.id(), List.of());
            if (!points.isEmpty()) {
                XmlElement g = e.add("graphics");
                points.forEach(p -> g.add("position").attr("x", number(p.x())).attr("y", number(p.y())));
            }
            if (a.kind() != ArcKind.NORMAL || task && !points.isEmpty()) {
                XmlElement tool = e.add(ToolSpecific.block());
                if (a.kind() != ArcKind.NORMAL) {
                    tool.add("kind").attr("value", a.kind().xmlName());
                }
                points.forEach(p -> tool.add("point").attr("x", number(p.x())).attr("y", number(p.y())));
            }
        }
        StringWriter out = new StringWriter();
        try {
            out.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
            root.write(out, 0);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        return out.toString();
    }

    private static void label(XmlElement e, String name, String text) {
        e.add(name).add("text").text(text);
    }

    private static void position(XmlElement e, Optional<Position> p) {
        p.ifPresent(pos -> e.add("graphics").add("position").attr("x", number(pos.x())).attr("y", number(pos.y())));
    }

    private static String number(double v) {
        return v == Math.rint(v) && Math.abs(v) < 1e15 ? Long.toString((long) v) : Double.toString(v);
    }
}
