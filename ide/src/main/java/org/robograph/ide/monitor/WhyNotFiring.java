package org.robograph.ide.monitor;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Optional;
import java.util.Set;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.robograph.dispatch.bus.NamePattern;
import org.robograph.nets.expr.ExpressionEngine;
import org.robograph.nets.expr.ExpressionException;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.Marking;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;

/**
 * "Why isn't it firing?" for one transition of one instance, from what the monitor knows: the places that
 * block it ({@code FiringRule.blocking}), the trigger and when its type was last seen, a timer's time
 * left, and each top-level part of the guard evaluated with the current values ({@link GuardParts},
 * {@link MonitorContext}) so the false one is named.
 */
public final class WhyNotFiring {
    private static final Pattern LAST = Pattern.compile("\\blast\\(\\s*['\"]([^'\"]+)['\"]");

    /** A part of the guard and what it gave: {@code true}, {@code false}, or why it could not be evaluated. */
    public record GuardCheck(String joiner, String source, String outcome) {
        public boolean isFalse() {
            return outcome.equals("false");
        }
    }

    private final PetriNet net;
    private final MonitoredInstance instance;
    private final SeenMessages seen;
    private final long wallMs;

    public WhyNotFiring(PetriNet net, MonitoredInstance instance, SeenMessages seen, long wallMs) {
        this.net = net;
        this.instance = instance;
        this.seen = seen;
        this.wallMs = wallMs;
    }

    private Optional<Transition> transition(String id) {
        return net.transitions().stream().filter(x -> x.id().equals(id)).findFirst();
    }

    /** The message the trigger waits for, the scope's default when the trigger names no sender. */
    private Optional<SeenMessage> triggerMessage(Transition t) {
        if (t.trigger().orElse(null) instanceof Trigger.OnMessage on) {
            return seen.latest(on.type(), on.from().orElse(NamePattern.namespaceOf(instance.dispatcher())));
        }
        return Optional.empty();
    }

    /** Each top-level part of the guard with its value now; empty without a guard. */
    public List<GuardCheck> guard(String transitionId) {
        Optional<Transition> t = transition(transitionId);
        if (t.isEmpty() || t.get().guard().isEmpty()) {
            return List.of();
        }
        MonitorContext context = new MonitorContext(instance, triggerMessage(t.get()), seen, wallMs);
        List<GuardCheck> out = new ArrayList<>();
        for (GuardParts.Part p : GuardParts.split(t.get().guard().get().source())) {
            String outcome;
            try {
                Object v = ExpressionEngine.shared().compile(p.source()).evaluate(context);
                outcome = v instanceof Boolean b ? b.toString() : "not a boolean: " + v;
            } catch (ExpressionException e) {
                outcome = "cannot evaluate: " + e.getMessage();
            }
            out.add(new GuardCheck(p.joiner(), p.source(), outcome));
        }
        return out;
    }

    /** The last message seen of each type the transition waits for: its trigger and every {@code last('T')}. */
    public List<SeenMessage> awaited(String transitionId) {
        Optional<Transition> t = transition(transitionId);
        if (t.isEmpty()) {
            return List.of();
        }
        Set<String> types = new LinkedHashSet<>();
        if (t.get().trigger().orElse(null) instanceof Trigger.OnMessage on) {
            types.add(on.type());
        }
        t.get().guard().ifPresent(g -> {
            Matcher m = LAST.matcher(g.source());
            while (m.find()) {
                types.add(m.group(1));
            }
        });
        List<SeenMessage> out = new ArrayList<>();
        for (String type : types) {
            List<SeenMessage> of = seen.ofType(type);
            if (!of.isEmpty()) {
                out.add(of.get(0));
            }
        }
        return out;
    }

    /** The whole answer as text, one finding per line. */
    public String explain(String transitionId) {
        FiringRule rule = FiringRule.of(net);
        Optional<Integer> index = rule.transitionIndex(transitionId);
        Optional<Transition> t = transition(transitionId);
        if (index.isEmpty() || t.isEmpty()) {
            return "No transition '" + transitionId + "' in " + net.name() + ".";
        }
        int[] marked = instance.marking().stream().map(rule::placeIndex).flatMap(Optional::stream).mapToInt(i -> i).toArray();
        FiringRule.Blocking b = rule.blocking(Marking.of(rule.placeCount(), marked), index.get());
        StringBuilder out = new StringBuilder();
        if (!b.unmarkedInputs().isEmpty()) {
            out.append("Input places without a mark: ").append(String.join(", ", b.unmarkedInputs())).append(".\n");
        }
        if (!b.markedInhibitors().isEmpty()) {
            out.append("Marked places behind inhibitor arcs: ").append(String.join(", ", b.markedInhibitors())).append(".\n");
        }
        if (!b.occupiedOutputs().isEmpty()) {
            out.append("Output places already marked (contact): ").append(String.join(", ", b.occupiedOutputs())).append(".\n");
        }
        if (out.length() == 0) {
            out.append("Enabled by the marking.\n");
        }
        Trigger trigger = t.get().trigger().orElse(null);
        if (trigger instanceof Trigger.OnMessage on) {
            out.append("Waits for a message ").append(on.type()).append(on.from().map(f -> " from " + f).orElse(""));
            out.append(seen.ofType(on.type()).stream().findFirst().map(m -> "; last seen " + m.time() + " from " + m.from())
                    .orElse("; not seen since the monitor connected")).append(".\n");
        } else if (trigger instanceof Trigger.OnTimer timer) {
            out.append("Waits for timer '").append(timer.name()).append("' to expire: ");
            out.append(instance.timerRemaining(timer.name(), wallMs)
                    .map(left -> String.format(Locale.ROOT, "%.1f s left", left)
                            + " (from the snapshot at dispatcher time " + String.format(Locale.ROOT, "%.1f", instance.timersAt()) + " s)")
                    .orElse("not running at the last snapshot")).append(".\n");
        } else {
            out.append("Immediate (no trigger).\n");
        }
        t.get().guard().ifPresent(g -> {
            List<GuardCheck> checks = guard(transitionId);
            boolean anyFalse = checks.stream().anyMatch(GuardCheck::isFalse);
            out.append("Guard: ").append(g.source()).append(anyFalse ? " (false now)" : "").append('\n');
            for (GuardCheck c : checks) {
                out.append("  ").append(c.joiner().isEmpty() ? "" : c.joiner() + " ").append(c.source()).append("  ->  ")
                        .append(c.outcome()).append(c.isFalse() ? "   <-- false" : "").append('\n');
            }
        });
        for (SeenMessage m : awaited(transitionId)) {
            out.append("Last ").append(m.type()).append(": from ").append(m.from()).append(" at ").append(m.time())
                    .append(", fields ").append(m.fields()).append('\n');
        }
        return out.toString().stripTrailing();
    }
}
