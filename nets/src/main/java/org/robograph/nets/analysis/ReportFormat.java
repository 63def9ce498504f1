package org.robograph.nets.analysis;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Collectors;

/**
 * Renders an {@link AnalysisReport} for people (a readable report) or as a tree of maps, lists and scalars
 * for a JSON writer (snake_case keys; {@code null} for "unknown").
 */
public final class ReportFormat {
    private ReportFormat() {
    }

    public static Map<String, Object> tree(AnalysisReport r) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("net", r.net());
        m.put("semantics", r.semantics());
        m.put("abstraction", r.abstraction());
        m.put("states", r.states());
        m.put("edges", r.edges());
        m.put("complete", r.complete());
        m.put("stop_reason", r.stopReason().isEmpty() ? null : r.stopReason());
        m.put("seconds", r.seconds());
        m.put("cpu_seconds", r.cpuSeconds());
        m.put("memory_bytes", r.memoryBytes());
        m.put("bounded", r.bounded().orElse(null));
        m.put("safe", r.safe().orElse(null));
        m.put("unsafe_witness", r.unsafeWitness().map(ReportFormat::witness).orElse(null));
        m.put("unbounded_witness", r.unboundedWitness().map(ReportFormat::witness).orElse(null));
        m.put("place_bounds", r.placeBounds());
        m.put("max_tokens_per_marking", r.maxTokensPerMarking());
        m.put("dead_markings", r.deadMarkings());
        m.put("deadlock_count", r.deadlockCount());
        m.put("deadlocks", r.deadlocks().stream().map(ReportFormat::witness).toList());
        m.put("dead_transitions", r.deadTransitions().orElse(null));
        m.put("quasi_live", r.quasiLive().orElse(null));
        m.put("live", r.live().orElse(null));
        m.put("non_live_transitions", r.nonLiveTransitions().orElse(null));
        m.put("proper_ending_always_reachable", r.properEndingAlwaysReachable().orElse(null));
        m.put("no_ending_witness", r.noEndingWitness().map(ReportFormat::witness).orElse(null));
        m.put("stable_marking", r.stableMarking().orElse(null));
        m.put("stable_places", r.stablePlaces().orElse(null));
        List<Object> races = new ArrayList<>();
        for (Race race : r.races()) {
            Map<String, Object> x = new LinkedHashMap<>();
            x.put("transitions", List.of(race.first(), race.second()));
            x.put("trigger", race.trigger());
            x.put("conflict", race.conflict());
            x.put("both_guarded", race.guarded());
            x.put("witness", witness(race.witness()));
            races.add(x);
        }
        m.put("races", races);
        m.put("subnet_problems", r.subnetProblems());
        m.put("p_invariants", r.pInvariants());
        m.put("p_invariants_complete", r.pInvariantsComplete());
        m.put("t_invariants", r.tInvariants());
        m.put("t_invariants_complete", r.tInvariantsComplete());
        m.put("structurally_bounded", r.structurallyBounded().orElse(null));
        m.put("structural_bounds", r.structuralBounds());
        m.put("problems", r.problems());
        return m;
    }

    private static Map<String, Object> witness(Witness w) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("marking", w.marking());
        m.put("sequence", w.sequence());
        return m;
    }

    public static String text(AnalysisReport r) {
        StringBuilder b = new StringBuilder();
        b.append("Net ").append(r.net()).append(", ").append(r.semantics()).append(" semantics\n");
        b.append("  note: ").append(r.abstraction()).append('\n');
        b.append(String.format(Locale.ROOT, "  states %d, edges %d, %s (%.3f s, %.1f MiB)%n", r.states(), r.edges(),
                r.complete() ? "complete" : "INCOMPLETE: " + r.stopReason(), r.seconds(), r.memoryBytes() / 1048576.0));
        if (r.complete() && !r.stopReason().isEmpty()) {
            b.append("  note: ").append(r.stopReason()).append('\n');
        }
        line(b, "bounded", r.bounded());
        line(b, "1-safe", r.safe());
        r.unsafeWitness().ifPresent(w -> b.append("    more than one token: ").append(witnessText(w)).append('\n'));
        r.unboundedWitness().ifPresent(w -> b.append("    growing without bound along: ").append(w.sequence()).append('\n'));
        b.append("  dead markings ").append(r.deadMarkings()).append(", deadlocks (not proper endings) ")
                .append(r.deadlockCount()).append('\n');
        for (Witness w : r.deadlocks()) {
            b.append("    deadlock ").append(witnessText(w)).append('\n');
        }
        b.append("  dead transitions: ").append(r.deadTransitions().map(Object::toString).orElse("unknown")).append('\n');
        line(b, "quasi-live", r.quasiLive());
        line(b, "live", r.live());
        r.nonLiveTransitions().filter(l -> !l.isEmpty() && l.size() <= 20)
                .ifPresent(l -> b.append("    not live: ").append(l).append('\n'));
        if (r.properEndingAlwaysReachable().isEmpty() && r.complete()) {
            b.append("  proper ending always reachable: not applicable (a plain P/T net has no proper ending)\n");
        } else {
            line(b, "proper ending always reachable", r.properEndingAlwaysReachable());
        }
        r.noEndingWitness().ifPresent(w -> b.append("    no proper ending reachable from ").append(witnessText(w)).append('\n'));
        line(b, "stable marking", r.stableMarking());
        r.stablePlaces().filter(l -> !l.isEmpty()).ifPresent(l -> b.append("    constant places: ").append(l).append('\n'));
        b.append("  place bounds: ").append(r.placeBounds()).append('\n');
        for (Race race : r.races()) {
            b.append("  warning: race: ").append(race.first()).append(" and ").append(race.second())
                    .append(" both wait on ").append(race.trigger())
                    .append(race.conflict() ? " and share an input place (only the first by priority fires)"
                            : " (one event fires both)")
                    .append(race.guarded() ? "; both are guarded, check the guards exclude each other" : "")
                    .append(", enabled together after ").append(race.witness().sequence()).append('\n');
        }
        for (String p : r.subnetProblems()) {
            b.append("  sub-net call: ").append(p).append('\n');
        }
        b.append("  P-invariants").append(r.pInvariantsComplete() ? "" : " (not computed: size bound)").append(": ")
                .append(invariants(r.pInvariants())).append('\n');
        b.append("  T-invariants").append(r.tInvariantsComplete() ? "" : " (not computed: size bound)").append(": ")
                .append(invariants(r.tInvariants())).append('\n');
        line(b, "structurally bounded (every place covered by a P-invariant)", r.structurallyBounded());
        List<String> problems = r.problems();
        b.append(problems.isEmpty() ? "No problem found.\n" : problems.size() + " problem(s).\n");
        return b.toString();
    }

    private static String invariants(List<Map<String, Long>> list) {
        if (list.isEmpty()) {
            return "none";
        }
        String s = list.stream().limit(20).map(ReportFormat::sum).collect(Collectors.joining("; "));
        return list.size() > 20 ? s + "; ... (" + list.size() + " in all)" : s;
    }

    private static String sum(Map<String, Long> y) {
        return y.entrySet().stream().map(e -> (e.getValue() == 1 ? "" : e.getValue() + "·") + e.getKey())
                .collect(Collectors.joining(" + "));
    }

    private static String witnessText(Witness w) {
        String marking = w.marking().entrySet().stream()
                .map(e -> e.getValue() == 1 ? e.getKey() : e.getKey() + "×" + e.getValue())
                .collect(Collectors.joining(", ", "{", "}"));
        return marking + " after " + (w.sequence().isEmpty() ? "the start" : String.join(" ", w.sequence()));
    }

    private static void line(StringBuilder b, String what, Optional<Boolean> value) {
        b.append("  ").append(what).append(": ").append(value.map(v -> v ? "yes" : "NO").orElse("unknown")).append('\n');
    }
}
