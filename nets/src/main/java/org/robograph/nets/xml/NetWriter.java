package org.robograph.nets.xml;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.List;
import java.util.Optional;

import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.Variable;

/**
 * Writes nets in the canonical form of format version 1: UTF-8, two-space indentation, sections and
 * attributes in a fixed order, defaults left out, one element per line. The output depends only on the
 * net, so {@code write(read(write(n)))} equals {@code write(n)} and version control shows real changes.
 */
public final class NetWriter {
    private static final String INDENT = "  ";

    private final StringBuilder out = new StringBuilder(4096);

    private NetWriter() {
    }

    public static String write(PetriNet net) {
        NetWriter w = new NetWriter();
        w.net(net);
        return w.out.toString();
    }

    /** Writes the canonical form to {@code file}, replacing it atomically where the file system allows. */
    public static void write(PetriNet net, Path file) {
        String xml = write(net);
        Path dir = file.toAbsolutePath().getParent();
        try {
            Path tmp = Files.createTempFile(dir, "." + file.getFileName(), ".tmp");
            try {
                Files.writeString(tmp, xml, StandardCharsets.UTF_8);
                try {
                    Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
                } catch (AtomicMoveNotSupportedException e) {
                    Files.move(tmp, file, StandardCopyOption.REPLACE_EXISTING);
                }
            } finally {
                Files.deleteIfExists(tmp);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write " + file + ": " + e.getMessage(), e);
        }
    }

    private void net(PetriNet net) {
        out.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        out.append("<net xmlns=\"").append(SecureXml.NAMESPACE).append('"');
        attr("name", net.name());
        out.append(">\n");
        net.description().ifPresent(d -> textElement(1, "description", "", d));
        if (!net.parameters().isEmpty()) {
            open(1, "parameters");
            for (Parameter p : net.parameters()) {
                start(2, "param");
                attr("name", p.name());
                attr("type", p.type().xmlName());
                p.defaultValue().ifPresent(d -> attr("default", d.source()));
                out.append("/>\n");
            }
            close(1, "parameters");
        }
        if (!net.variables().isEmpty()) {
            open(1, "variables");
            for (Variable v : net.variables()) {
                start(2, "var");
                attr("name", v.name());
                attr("type", v.type().xmlName());
                v.initial().ifPresent(i -> attr("initial", i.source()));
                out.append("/>\n");
            }
            close(1, "variables");
        }
        if (!net.places().isEmpty()) {
            open(1, "places");
            net.places().forEach(this::place);
            close(1, "places");
        }
        if (!net.transitions().isEmpty()) {
            open(1, "transitions");
            net.transitions().forEach(this::transition);
            close(1, "transitions");
        }
        if (!net.arcs().isEmpty()) {
            open(1, "arcs");
            net.arcs().forEach(this::arc);
            close(1, "arcs");
        }
        out.append("</net>\n");
    }

    private void place(Place p) {
        start(2, "place");
        attr("id", p.id());
        attr("name", p.name());
        if (p.marked()) {
            attr("marked", "true");
        }
        if (p.isFinal()) {
            attr("final", "true");
        }
        position(p.position());
        if (p.actions().isEmpty()) {
            out.append("/>\n");
            return;
        }
        out.append(">\n");
        p.actions().forEach(a -> action(3, a));
        close(2, "place");
    }

    private void transition(Transition t) {
        start(2, "transition");
        attr("id", t.id());
        attr("name", t.name());
        if (t.priority() != 0) {
            attr("priority", Integer.toString(t.priority()));
        }
        position(t.position());
        if (t.trigger().isEmpty() && t.guard().isEmpty() && t.actions().isEmpty()) {
            out.append("/>\n");
            return;
        }
        out.append(">\n");
        t.trigger().ifPresent(trigger -> {
            start(3, "on");
            if (trigger instanceof Trigger.OnMessage m) {
                attr("type", m.type());
                m.from().ifPresent(f -> attr("from", f));
            } else if (trigger instanceof Trigger.OnTimer timer) {
                attr("timer", timer.name());
            }
            out.append("/>\n");
        });
        t.guard().ifPresent(g -> textElement(3, "guard", "", g.source()));
        t.actions().forEach(a -> action(3, a));
        close(2, "transition");
    }

    private void action(int depth, Action action) {
        if (action instanceof Action.Publish p) {
            start(depth, "publish");
            attr("type", p.type());
            optionalAttr("to", p.to());
            if (p.fields().isEmpty() && p.data().isEmpty()) {
                out.append("/>\n");
                return;
            }
            out.append(">\n");
            named(depth + 1, "field", p.fields());
            p.data().ifPresent(d -> textElement(depth + 1, "data", "", d.source()));
            close(depth, "publish");
        } else if (action instanceof Action.SetVariable s) {
            textElement(depth, "set", attribute("var", s.variable()), s.value().source());
        } else if (action instanceof Action.StartTimer s) {
            start(depth, "start-timer");
            attr("name", s.name());
            attr("seconds", s.seconds().source());
            out.append("/>\n");
        } else if (action instanceof Action.StopTimer s) {
            start(depth, "stop-timer");
            attr("name", s.name());
            out.append("/>\n");
        } else if (action instanceof Action.RunNet r) {
            start(depth, "run");
            attr("net", r.net());
            optionalAttr("id", r.id());
            optionalAttr("to", r.to());
            r.mode().ifPresent(m -> attr("mode", m.xmlName()));
            optionalAttr("priority", r.priority());
            if (r.args().isEmpty()) {
                out.append("/>\n");
                return;
            }
            out.append(">\n");
            named(depth + 1, "arg", r.args());
            close(depth, "run");
        } else if (action instanceof Action.CancelNet c) {
            start(depth, "cancel");
            attr("id", c.id().source());
            out.append("/>\n");
        } else if (action instanceof Action.LogMessage l) {
            textElement(depth, "log", "", l.message().source());
        }
    }

    private void named(int depth, String element, List<NamedExpr> items) {
        for (NamedExpr item : items) {
            textElement(depth, element, attribute("name", item.name()), item.value().source());
        }
    }

    private void arc(Arc arc) {
        start(2, "arc");
        arc.id().ifPresent(id -> attr("id", id));
        attr("from", arc.from());
        attr("to", arc.to());
        if (arc.kind() != ArcKind.NORMAL) {
            attr("kind", arc.kind().xmlName());
        }
        if (arc.points().isEmpty()) {
            out.append("/>\n");
            return;
        }
        out.append(">\n");
        for (Position p : arc.points()) {
            start(3, "point");
            attr("x", number(p.x()));
            attr("y", number(p.y()));
            out.append("/>\n");
        }
        close(2, "arc");
    }

    private void position(Optional<Position> position) {
        position.ifPresent(p -> {
            attr("x", number(p.x()));
            attr("y", number(p.y()));
        });
    }

    /** Integral values without a fraction ({@code 80}, not {@code 80.0}); others exactly as Java prints them. */
    static String number(double d) {
        if (!Double.isFinite(d)) {
            throw new IllegalArgumentException("position " + d + " cannot be written: positions are finite numbers");
        }
        if (d == 0 && Double.doubleToRawLongBits(d) != 0) {
            return "-0";
        }
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return Double.toString(d);
    }

    private void textElement(int depth, String name, String attributes, String text) {
        indent(depth);
        out.append('<').append(name).append(attributes).append('>');
        escapeText(text);
        out.append("</").append(name).append(">\n");
    }

    private void open(int depth, String name) {
        indent(depth);
        out.append('<').append(name).append(">\n");
    }

    private void close(int depth, String name) {
        indent(depth);
        out.append("</").append(name).append(">\n");
    }

    private void start(int depth, String name) {
        indent(depth);
        out.append('<').append(name);
    }

    private void indent(int depth) {
        out.append(INDENT.repeat(depth));
    }

    private void optionalAttr(String name, Optional<Expr> value) {
        value.ifPresent(v -> attr(name, v.source()));
    }

    private void attr(String name, String value) {
        out.append(attribute(name, value));
    }

    private static String attribute(String name, String value) {
        StringBuilder b = new StringBuilder(value.length() + name.length() + 4);
        b.append(' ').append(name).append("=\"");
        for (int i = 0; i < value.length(); i++) {
            char c = value.charAt(i);
            switch (c) {
                case '&' -> b.append("&amp;");
                case '<' -> b.append("&lt;");
                case '"' -> b.append("&quot;");
                case '\n' -> b.append("&#10;");
                case '\r' -> b.append("&#13;");
                case '\t' -> b.append("&#9;");
                default -> b.append(checked(c, value));
            }
        }
        return b.append('"').toString();
    }

    private void escapeText(String text) {
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            switch (c) {
                case '&' -> out.append("&amp;");
                case '<' -> out.append("&lt;");
                case '>' -> out.append(i >= 2 && text.startsWith("]]", i - 2) ? "&gt;" : ">");
                case '\r' -> out.append("&#13;");
                case '\n', '\t' -> out.append(c);
                default -> out.append(checked(c, text));
            }
        }
    }

    private static char checked(char c, String in) {
        if (c < 0x20 || c == 0xFFFE || c == 0xFFFF) {
            throw new IllegalArgumentException("character U+" + String.format("%04X", (int) c)
                    + " cannot be written in XML 1.0 (in '" + in + "')");
        }
        return c;
    }
}
