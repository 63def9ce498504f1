package org.robograph.dispatch.engine;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.robograph.nets.expr.CompiledExpression;
import org.robograph.nets.expr.ExpressionEngine;
import org.robograph.nets.expr.ExpressionException;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;

/**
 * Everything about a net that does not change between instances, computed once per net and shared:
 * its {@link FiringRule}, every expression compiled, transitions indexed by trigger and sorted by
 * priority then declaration order, and the message types the net listens to.
 */
public final class CompiledNet {
    private static final Map<PetriNet, CompiledNet> CACHE = new ConcurrentHashMap<>();
    private static final Pattern LAST_CALL = Pattern.compile("\\blast\\s*\\(\\s*['\"]([^'\"]+)['\"]");

    final PetriNet net;
    final FiringRule rule;
    final CTransition[] transitions;
    final List<Op>[] placeActions;
    final Map<String, int[]> byMessageType = new HashMap<>();
    final Map<String, int[]> byTimer = new HashMap<>();
    /** Immediate transitions in firing order. */
    final int[] immediateOrder;
    /** For each place, positions in {@link #immediateOrder} of immediates that need it marked. */
    final int[][] immediatesByInput;
    /** Positions of immediates that need no marked place. */
    final int[] immediateSources;
    final Set<String> listenedTypes;
    final Set<String> lastTypes;
    final CompiledExpression[] variableInitials;
    final boolean hasReturn;

    private CompiledNet(PetriNet net) {
        this.net = net;
        this.rule = FiringRule.of(net);
        int tc = net.transitions().size();
        transitions = new CTransition[tc];
        Set<String> lasts = new LinkedHashSet<>();
        for (int t = 0; t < tc; t++) {
            Transition tr = net.transitions().get(t);
            String element = "transition '" + tr.id() + "'";
            Optional<CompiledExpression> guard = tr.guard().map(g -> compile(element + " guard", g, lasts));
            transitions[t] = new CTransition(t, tr, guard.orElse(null), compileActions(element, tr.actions(), lasts),
                    rule.enteredPlaces(t));
        }
        @SuppressWarnings("unchecked")
        List<Op>[] pa = new List[net.places().size()];
        for (int p = 0; p < pa.length; p++) {
            Place place = net.places().get(p);
            pa[p] = compileActions("place '" + place.id() + "'", place.actions(), lasts);
        }
        placeActions = pa;
        variableInitials = new CompiledExpression[net.variables().size()];
        for (int v = 0; v < variableInitials.length; v++) {
            var variable = net.variables().get(v);
            variableInitials[v] = variable.initial().map(e -> compile("variable '" + variable.name() + "'", e, lasts)).orElse(null);
        }
        hasReturn = net.variable(org.robograph.nets.model.Variable.RETURN).isPresent();

        Integer[] order = new Integer[tc];
        for (int t = 0; t < tc; t++) {
            order[t] = t;
        }
        java.util.Arrays.sort(order, Comparator.comparingInt((Integer t) -> -transitions[t].source.priority())
                .thenComparingInt(t -> t));
        Map<String, List<Integer>> msg = new LinkedHashMap<>();
        Map<String, List<Integer>> tim = new LinkedHashMap<>();
        List<Integer> imm = new ArrayList<>();
        for (int t : order) {
            Optional<Trigger> trig = transitions[t].source.trigger();
            if (trig.isEmpty()) {
                imm.add(t);
            } else if (trig.get() instanceof Trigger.OnMessage m) {
                msg.computeIfAbsent(m.type(), k -> new ArrayList<>()).add(t);
            } else if (trig.get() instanceof Trigger.OnTimer tm) {
                tim.computeIfAbsent(tm.name(), k -> new ArrayList<>()).add(t);
            }
        }
        msg.forEach((k, v) -> byMessageType.put(k, v.stream().mapToInt(Integer::intValue).toArray()));
        tim.forEach((k, v) -> byTimer.put(k, v.stream().mapToInt(Integer::intValue).toArray()));
        immediateOrder = imm.stream().mapToInt(Integer::intValue).toArray();

        int pc = net.places().size();
        List<List<Integer>> byInput = new ArrayList<>();
        for (int p = 0; p < pc; p++) {
            byInput.add(new ArrayList<>());
        }
        List<Integer> sources = new ArrayList<>();
        for (int pos = 0; pos < immediateOrder.length; pos++) {
            String tid = transitions[immediateOrder[pos]].source.id();
            boolean any = false;
            for (Arc a : net.arcs()) {
                if (a.to().equals(tid) && a.kind() != ArcKind.INHIBITOR) {
                    Optional<Integer> p = rule.placeIndex(a.from());
                    if (p.isPresent()) {
                        byInput.get(p.get()).add(pos);
                        any = true;
                    }
                }
            }
            if (!any) {
                sources.add(pos);
            }
        }
        immediatesByInput = new int[pc][];
        for (int p = 0; p < pc; p++) {
            immediatesByInput[p] = byInput.get(p).stream().mapToInt(Integer::intValue).distinct().toArray();
        }
        immediateSources = sources.stream().mapToInt(Integer::intValue).toArray();
        lastTypes = Set.copyOf(lasts);
        Set<String> listened = new LinkedHashSet<>(byMessageType.keySet());
        listened.addAll(lasts);
        listenedTypes = Set.copyOf(listened);
    }

    /** The compiled form of {@code net}, cached by content. Throws {@link NetCompileException} on a bad expression. */
    public static CompiledNet of(PetriNet net) {
        CompiledNet c = CACHE.get(net);
        if (c == null) {
            c = new CompiledNet(net);
            CompiledNet prev = CACHE.putIfAbsent(net, c);
            if (prev != null) {
                c = prev;
            }
            if (CACHE.size() > 1000) {
                CACHE.clear();
            }
        }
        return c;
    }

    public PetriNet net() {
        return net;
    }

    public FiringRule rule() {
        return rule;
    }

    /** Message types the net's triggers and {@code last(...)} calls need. */
    public Set<String> listenedTypes() {
        return listenedTypes;
    }

    /** The sender patterns of triggers on {@code type} that replace the scope ({@code from=}). */
    public Set<String> fromPatterns(String type) {
        Set<String> out = new LinkedHashSet<>();
        for (int t : byMessageType.getOrDefault(type, new int[0])) {
            if (transitions[t].source.trigger().get() instanceof Trigger.OnMessage m && m.from().isPresent()) {
                out.add(m.from().get());
            }
        }
        return out;
    }

    private static CompiledExpression compile(String element, Expr e, Set<String> lasts) {
        Matcher m = LAST_CALL.matcher(e.source());
        while (m.find()) {
            lasts.add(m.group(1));
        }
        try {
            return ExpressionEngine.shared().compile(e.source());
        } catch (ExpressionException ex) {
            throw new NetCompileException(element + ": " + ex.getMessage(), ex);
        }
    }

    private static List<Op> compileActions(String element, List<Action> actions, Set<String> lasts) {
        List<Op> ops = new ArrayList<>(actions.size());
        for (Action a : actions) {
            ops.add(compileAction(element, a, lasts));
        }
        return List.copyOf(ops);
    }

    private static Op compileAction(String element, Action a, Set<String> lasts) {
        if (a instanceof Action.Publish p) {
            return new Op.Publish(element + ": publish '" + p.type() + "'", p.type(),
                    p.to().map(e -> compile(element, e, lasts)).orElse(null), names(p.fields()),
                    compileAll(element, p.fields(), lasts), p.data().map(e -> compile(element, e, lasts)).orElse(null));
        } else if (a instanceof Action.SetVariable s) {
            return new Op.Set(element + ": set '" + s.variable() + "'", s.variable(), compile(element, s.value(), lasts));
        } else if (a instanceof Action.StartTimer s) {
            return new Op.StartTimer(element + ": start-timer '" + s.name() + "'", s.name(),
                    compile(element, s.seconds(), lasts));
        } else if (a instanceof Action.StopTimer s) {
            return new Op.StopTimer(element + ": stop-timer '" + s.name() + "'", s.name());
        } else if (a instanceof Action.RunNet r) {
            return new Op.Run(element + ": run '" + r.net() + "'", r.net(),
                    r.id().map(e -> compile(element, e, lasts)).orElse(null),
                    r.to().map(e -> compile(element, e, lasts)).orElse(null), r.mode().orElse(RunMode.PARALLEL),
                    r.priority().map(e -> compile(element, e, lasts)).orElse(null),
                    names(r.args()), compileAll(element, r.args(), lasts));
        } else if (a instanceof Action.CancelNet c) {
            return new Op.Cancel(element + ": cancel", compile(element, c.id(), lasts));
        } else if (a instanceof Action.LogMessage l) {
            return new Op.Log(element + ": log", compile(element, l.message(), lasts));
        }
        throw new IllegalArgumentException("unknown action " + a);
    }

    private static String[] names(List<NamedExpr> list) {
        return list.stream().map(NamedExpr::name).toArray(String[]::new);
    }

    private static CompiledExpression[] compileAll(String element, List<NamedExpr> list, Set<String> lasts) {
        return list.stream().map(n -> compile(element, n.value(), lasts)).toArray(CompiledExpression[]::new);
    }

    static final class CTransition {
        final int index;
        final Transition source;
        final String element;
        final CompiledExpression guard;
        final List<Op> actions;
        final int[] entered;

        CTransition(int index, Transition source, CompiledExpression guard, List<Op> actions, int[] entered) {
            this.index = index;
            this.source = source;
            this.element = "transition '" + source.id() + "'";
            this.guard = guard;
            this.actions = actions;
            this.entered = entered;
        }
    }

    /** An action with its expressions compiled; {@code element} names it in errors. */
    sealed interface Op {
        String element();

        record Publish(String element, String type, CompiledExpression to, String[] fieldNames,
                       CompiledExpression[] fields, CompiledExpression data) implements Op {
        }

        record Set(String element, String variable, CompiledExpression value) implements Op {
        }

        record StartTimer(String element, String name, CompiledExpression seconds) implements Op {
        }

        record StopTimer(String element, String name) implements Op {
        }

        record Run(String element, String net, CompiledExpression id, CompiledExpression to, RunMode mode,
                   CompiledExpression priority, String[] argNames, CompiledExpression[] args) implements Op {
        }

        record Cancel(String element, CompiledExpression id) implements Op {
        }

        record Log(String element, CompiledExpression message) implements Op {
        }
    }
}
