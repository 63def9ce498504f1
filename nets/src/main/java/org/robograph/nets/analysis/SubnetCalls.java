package org.robograph.nets.analysis;

import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.function.Function;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.Variable;

/**
 * {@code <run net=...>} actions checked against the called nets, statically (no state space needed):
 * <ul>
 * <li>the called net is in the library;</li>
 * <li>every argument names a parameter it declares, every parameter without default gets one, and a literal
 *     argument has the parameter's type;</li>
 * <li>a transition waiting for {@code End_Petri_Net} that compares {@code msg.result} with a literal only
 *     compares it with a value the called net can return: the literal initial value of its {@code return}
 *     variable or one a {@code <set var="return">} assigns. The call is identified by {@code msg.id == 'ID'}
 *     (the literal {@code id} of a run action) or {@code msg.net == 'NAME'}; otherwise any net this net
 *     calls. When the called net computes its result ({@code return} set from a non-literal expression) its
 *     results are unknown and nothing is said.</li>
 * </ul>
 */
final class SubnetCalls {
    static final String END_MESSAGE = "End_Petri_Net";

    private static final String LITERAL = "'(?:[^'\\\\]|\\\\.)*'|\"(?:[^\"\\\\]|\\\\.)*\"|-?\\d+(?:\\.\\d+)?|true|false|null";
    private static final String OP = "\\s*(?:==|!=)\\s*";

    private final PetriNet net;
    private final Function<String, Optional<PetriNet>> library;
    private final List<String> problems = new ArrayList<>();

    private SubnetCalls(PetriNet net, Function<String, Optional<PetriNet>> library) {
        this.net = net;
        this.library = library;
    }

    static List<String> problems(PetriNet net, Function<String, Optional<PetriNet>> library) {
        SubnetCalls c = new SubnetCalls(net, library);
        Map<String, String> netById = new LinkedHashMap<>();
        Set<String> called = new LinkedHashSet<>();
        net.places().forEach(p -> p.actions().forEach(a -> c.checkCall("place '" + p.id() + "'", a, netById, called)));
        net.transitions().forEach(t -> t.actions().forEach(a -> c.checkCall("transition '" + t.id() + "'", a, netById, called)));
        for (Transition t : net.transitions()) {
            if (t.trigger().orElse(null) instanceof Trigger.OnMessage m && m.type().equals(END_MESSAGE)) {
                c.checkResults(t, netById, called);
            }
        }
        return c.problems;
    }

    private void checkCall(String where, Action action, Map<String, String> netById, Set<String> called) {
        if (!(action instanceof Action.RunNet run)) {
            return;
        }
        run.id().flatMap(id -> literal(id.source())).filter(v -> v instanceof String)
                .ifPresent(id -> netById.putIfAbsent((String) id, run.net()));
        Optional<PetriNet> callee = library.apply(run.net());
        if (callee.isEmpty()) {
            problems.add(where + " runs net '" + run.net() + "', which is not in the library");
            return;
        }
        called.add(run.net());
        PetriNet target = callee.get();
        for (NamedExpr arg : run.args()) {
            Optional<Parameter> param = target.parameter(arg.name());
            if (param.isEmpty()) {
                problems.add(where + " passes argument '" + arg.name() + "' that net '" + run.net()
                        + "' does not declare (parameters: " + target.parameters().stream().map(Parameter::name).toList() + ")");
                continue;
            }
            Optional<Object> value = literal(arg.value().source()).filter(v -> v != NULL).map(SubnetCalls::runtime);
            if (value.isPresent() && !param.get().type().accepts(value.get())) {
                problems.add(where + " passes " + arg.value().source().trim() + " as argument '" + arg.name()
                        + "' of net '" + run.net() + "', which expects " + param.get().type().xmlName());
            }
        }
        for (Parameter p : target.parameters()) {
            boolean given = run.args().stream().anyMatch(a -> a.name().equals(p.name()));
            if (!given && p.defaultValue().isEmpty()) {
                problems.add(where + " runs net '" + run.net() + "' without its required parameter '" + p.name() + "'");
            }
        }
    }

    private void checkResults(Transition t, Map<String, String> netById, Set<String> called) {
        List<String> texts = new ArrayList<>();
        t.guard().map(Expr::source).ifPresent(texts::add);
        for (Action a : t.actions()) {
            texts.addAll(expressions(a));
        }
        String all = String.join("\n", texts);
        Set<String> targets = new LinkedHashSet<>();
        for (Object id : compared(all, "id")) {
            Optional.ofNullable(netById.get(String.valueOf(id))).ifPresent(targets::add);
        }
        for (Object name : compared(all, "net")) {
            targets.add(String.valueOf(name));
        }
        if (targets.isEmpty()) {
            targets.addAll(called);
        }
        targets.retainAll(called);
        List<Object> compared = compared(all, "result");
        if (targets.isEmpty() || compared.isEmpty()) {
            return;
        }
        Set<Object> possible = new LinkedHashSet<>();
        for (String name : targets) {
            Optional<Set<Object>> r = results(library.apply(name).orElseThrow());
            if (r.isEmpty()) {
                return;
            }
            possible.addAll(r.get());
        }
        for (Object value : compared) {
            if (value != NULL && !possible.contains(canonical(value))) {
                problems.add("transition '" + t.id() + "' compares msg.result with " + show(value) + ", which "
                        + (targets.size() == 1 ? "net '" + targets.iterator().next() + "'" : "none of nets " + targets)
                        + " ever returns (" + (possible.isEmpty() ? "no 'return' variable: the result is null"
                        : "it returns " + possible.stream().map(SubnetCalls::show).toList()) + ")");
            }
        }
    }

    /**
     * The values {@code net} can return, canonical; empty set when it declares no {@code return} variable;
     * unknown when some value assigned to it is not a literal.
     */
    static Optional<Set<Object>> results(PetriNet net) {
        Optional<Variable> ret = net.variable(Variable.RETURN);
        if (ret.isEmpty()) {
            return Optional.of(Set.of());
        }
        Set<Object> out = new LinkedHashSet<>();
        List<Expr> assigned = new ArrayList<>();
        ret.get().initial().ifPresentOrElse(assigned::add, () -> out.add(NULL));
        net.places().forEach(p -> p.actions().forEach(a -> assignment(a).ifPresent(assigned::add)));
        net.transitions().forEach(t -> t.actions().forEach(a -> assignment(a).ifPresent(assigned::add)));
        for (Expr e : assigned) {
            Optional<Object> v = literal(e.source());
            if (v.isEmpty()) {
                return Optional.empty();
            }
            out.add(canonical(v.get()));
        }
        return Optional.of(out);
    }

    private static Optional<Expr> assignment(Action a) {
        return a instanceof Action.SetVariable set && set.variable().equals(Variable.RETURN)
                ? Optional.of(set.value()) : Optional.empty();
    }

    private static List<String> expressions(Action a) {
        List<String> out = new ArrayList<>();
        if (a instanceof Action.Publish p) {
            p.to().ifPresent(e -> out.add(e.source()));
            p.fields().forEach(f -> out.add(f.value().source()));
            p.data().ifPresent(e -> out.add(e.source()));
        } else if (a instanceof Action.SetVariable s) {
            out.add(s.value().source());
        } else if (a instanceof Action.StartTimer s) {
            out.add(s.seconds().source());
        } else if (a instanceof Action.RunNet r) {
            r.id().ifPresent(e -> out.add(e.source()));
            r.to().ifPresent(e -> out.add(e.source()));
            r.priority().ifPresent(e -> out.add(e.source()));
            r.args().forEach(x -> out.add(x.value().source()));
        } else if (a instanceof Action.CancelNet c) {
            out.add(c.id().source());
        } else if (a instanceof Action.LogMessage l) {
            out.add(l.message().source());
        }
        return out;
    }

    /** The literals that {@code msg.FIELD} is compared with ({@code ==} or {@code !=}, either side). */
    private static List<Object> compared(String text, String field) {
        String name = "msg\\s*\\.\\s*" + field + "\\b(?!\\s*[.\\[(])";
        Pattern p = Pattern.compile("(?<![\\w.])" + name + OP + "(" + LITERAL + ")|(" + LITERAL + ")" + OP + name);
        List<Object> out = new ArrayList<>();
        Matcher m = p.matcher(text);
        while (m.find()) {
            literal(m.group(1) != null ? m.group(1) : m.group(2)).ifPresent(out::add);
        }
        return out;
    }

    /** Stands for the literal {@code null} in sets (which cannot hold null). */
    private static final Object NULL = new Object() {
        @Override
        public String toString() {
            return "null";
        }
    };

    /** The value of {@code source} when it is exactly one literal: a String, BigDecimal, Boolean or NULL. */
    static Optional<Object> literal(String source) {
        String s = source.trim();
        if (s.isEmpty() || !s.matches(LITERAL)) {
            return Optional.empty();
        }
        char c = s.charAt(0);
        if (c == '\'' || c == '"') {
            return Optional.of(s.substring(1, s.length() - 1).replaceAll("\\\\(.)", "$1"));
        }
        return switch (s) {
            case "true" -> Optional.of(Boolean.TRUE);
            case "false" -> Optional.of(Boolean.FALSE);
            case "null" -> Optional.of(NULL);
            default -> Optional.of(new BigDecimal(s));
        };
    }

    /** A literal as the expression engine would produce it: whole numbers as longs, others as doubles. */
    private static Object runtime(Object v) {
        return v instanceof BigDecimal d ? (d.scale() <= 0 ? (Object) d.longValue() : (Object) d.doubleValue()) : v;
    }

    private static Object canonical(Object v) {
        return v instanceof BigDecimal d ? d.stripTrailingZeros() : v;
    }

    private static String show(Object v) {
        if (v instanceof String s) {
            return "'" + s + "'";
        }
        return v instanceof BigDecimal d ? d.toPlainString() : String.valueOf(v);
    }
}
