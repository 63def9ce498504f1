package org.robograph.nets.pnml;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

/**
 * RoboGraph's parts inside {@code <toolspecific tool="RoboGraph" version="1">}, spelled as in net.xml
 * (NET-FORMAT.md): {@code param}, {@code var}, {@code on}, {@code guard}, {@code priority}, {@code final},
 * {@code kind}, {@code point} and the action elements {@code publish}, {@code set}, {@code start-timer},
 * {@code stop-timer}, {@code run}, {@code cancel}, {@code log}.
 */
final class ToolSpecific {
    static final String TOOL = "RoboGraph";
    static final String VERSION = "1";

    private ToolSpecific() {
    }

    static XmlElement block() {
        return new XmlElement("toolspecific").attr("tool", TOOL).attr("version", VERSION);
    }

    static Optional<XmlElement> find(XmlElement owner) {
        return owner.children("toolspecific").stream()
                .filter(t -> t.attr("tool").map(TOOL::equals).orElse(false))
                .findFirst();
    }

    static XmlElement expr(String name, Expr e) {
        return new XmlElement(name).text(e.source());
    }

    static void writeParameter(XmlElement parent, Parameter p) {
        XmlElement e = parent.add("param").attr("name", p.name()).attr("type", p.type().xmlName());
        p.defaultValue().ifPresent(d -> e.attr("default", d.source()));
    }

    static void writeVariable(XmlElement parent, Variable v) {
        XmlElement e = parent.add("var").attr("name", v.name()).attr("type", v.type().xmlName());
        v.initial().ifPresent(d -> e.attr("initial", d.source()));
    }

    static void writeTrigger(XmlElement parent, Trigger t) {
        XmlElement on = parent.add("on");
        if (t instanceof Trigger.OnMessage m) {
            on.attr("type", m.type());
            m.from().ifPresent(f -> on.attr("from", f));
        } else {
            on.attr("timer", ((Trigger.OnTimer) t).name());
        }
    }

    static void writeAction(XmlElement parent, Action a) {
        if (a instanceof Action.Publish p) {
            XmlElement e = parent.add("publish").attr("type", p.type());
            p.to().ifPresent(to -> e.attr("to", to.source()));
            for (NamedExpr f : p.fields()) {
                e.add(expr("field", f.value())).attr("name", f.name());
            }
            p.data().ifPresent(d -> e.add(expr("data", d)));
        } else if (a instanceof Action.SetVariable s) {
            parent.add(expr("set", s.value())).attr("var", s.variable());
        } else if (a instanceof Action.StartTimer s) {
            parent.add("start-timer").attr("name", s.name()).attr("seconds", s.seconds().source());
        } else if (a instanceof Action.StopTimer s) {
            parent.add("stop-timer").attr("name", s.name());
        } else if (a instanceof Action.RunNet r) {
            XmlElement e = parent.add("run").attr("net", r.net());
            r.id().ifPresent(x -> e.attr("id", x.source()));
            r.to().ifPresent(x -> e.attr("to", x.source()));
            r.mode().ifPresent(x -> e.attr("mode", x.xmlName()));
            r.priority().ifPresent(x -> e.attr("priority", x.source()));
            for (NamedExpr arg : r.args()) {
                e.add(expr("arg", arg.value())).attr("name", arg.name());
            }
        } else if (a instanceof Action.CancelNet c) {
            parent.add("cancel").attr("id", c.id().source());
        } else if (a instanceof Action.LogMessage l) {
            parent.add(expr("log", l.message()));
        } else {
            throw new IllegalArgumentException("unknown action " + a);
        }
    }

    static boolean isAction(XmlElement e) {
        return switch (e.name) {
            case "publish", "set", "start-timer", "stop-timer", "run", "cancel", "log" -> true;
            default -> false;
        };
    }

    static Action readAction(XmlElement e, List<String> problems) {
        switch (e.name) {
            case "publish" -> {
                List<NamedExpr> fields = new ArrayList<>();
                Optional<Expr> data = Optional.empty();
                for (XmlElement c : e.children) {
                    if (c.name.equals("field")) {
                        fields.add(new NamedExpr(required(c, "name", problems), Expr.of(c.textContent().trim())));
                    } else if (c.name.equals("data")) {
                        data = Optional.of(Expr.of(c.textContent().trim()));
                    }
                }
                return new Action.Publish(required(e, "type", problems), e.attr("to").map(Expr::of), fields, data);
            }
            case "set" -> {
                return new Action.SetVariable(required(e, "var", problems), Expr.of(e.textContent().trim()));
            }
            case "start-timer" -> {
                return new Action.StartTimer(required(e, "name", problems), Expr.of(required(e, "seconds", problems)));
            }
            case "stop-timer" -> {
                return new Action.StopTimer(required(e, "name", problems));
            }
            case "run" -> {
                List<NamedExpr> args = new ArrayList<>();
                for (XmlElement c : e.children("arg")) {
                    args.add(new NamedExpr(required(c, "name", problems), Expr.of(c.textContent().trim())));
                }
                Optional<RunMode> mode = e.attr("mode").flatMap(RunMode::fromXmlName);
                if (e.attr("mode").isPresent() && mode.isEmpty()) {
                    problems.add("line " + e.line + ": unknown run mode '" + e.attr("mode").get() + "'");
                }
                return new Action.RunNet(required(e, "net", problems), e.attr("id").map(Expr::of),
                        e.attr("to").map(Expr::of), mode, e.attr("priority").map(Expr::of), args);
            }
            case "cancel" -> {
                return new Action.CancelNet(Expr.of(required(e, "id", problems)));
            }
            default -> {
                return new Action.LogMessage(Expr.of(e.textContent().trim()));
            }
        }
    }

    static Optional<Trigger> readTrigger(XmlElement on, List<String> problems) {
        if (on.attr("type").isPresent()) {
            return Optional.of(new Trigger.OnMessage(on.attr("type").get(), on.attr("from")));
        }
        if (on.attr("timer").isPresent()) {
            return Optional.of(new Trigger.OnTimer(on.attr("timer").get()));
        }
        problems.add("line " + on.line + ": <on> needs type= or timer=");
        return Optional.empty();
    }

    static ValueType type(XmlElement e, List<String> problems) {
        String t = e.attr("type").orElse("any");
        Optional<ValueType> v = ValueType.fromXmlName(t);
        if (v.isEmpty()) {
            problems.add("line " + e.line + ": unknown type '" + t + "'");
        }
        return v.orElse(ValueType.ANY);
    }

    static String required(XmlElement e, String attr, List<String> problems) {
        Optional<String> v = e.attr(attr);
        if (v.isEmpty()) {
            problems.add("line " + e.line + ": <" + e.name + "> lacks " + attr + "=");
        }
        return v.orElse("");
    }
}
