package org.robograph.nets.analysis;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * What {@link Analyzer} found. {@code Optional.empty()} (JSON {@code null}) means "not known": the
 * exploration was incomplete or the question does not apply (proper endings of a plain P/T net).
 * Every witness is a reachable marking with a shortest firing sequence to it.
 *
 * @param semantics        {@code binary} (the dispatcher's rule) or {@code pt}
 * @param states           reachable markings found (all of them when {@code complete})
 * @param edges            pairs (marking, enabled transition) over the expanded markings, self-loops included
 * @param deadMarkings     markings enabling nothing, proper endings included (the MCC's "deadlock")
 * @param deadlocks        dead markings that are not proper endings, shortest first (at most {@link Analyzer#MAX_WITNESSES})
 * @param seconds          wall time of the exploration; {@code cpuSeconds} its CPU time
 * @param placeBounds      most tokens seen on each place
 * @param structuralBounds bounds proved by P-invariants, for the places they cover
 */
public record AnalysisReport(
        String net, String semantics, String abstraction,
        long states, long edges, boolean complete, String stopReason, double seconds, double cpuSeconds, long memoryBytes,
        Optional<Boolean> bounded, Optional<Boolean> safe, Optional<Witness> unsafeWitness, Optional<Witness> unboundedWitness,
        Map<String, Long> placeBounds, long maxTokensPerMarking,
        long deadMarkings, long deadlockCount, List<Witness> deadlocks,
        Optional<List<String>> deadTransitions, Optional<Boolean> quasiLive,
        Optional<Boolean> live, Optional<List<String>> nonLiveTransitions,
        Optional<Boolean> properEndingAlwaysReachable, Optional<Witness> noEndingWitness,
        Optional<Boolean> stableMarking, Optional<List<String>> stablePlaces,
        List<Race> races, List<String> subnetProblems,
        List<Map<String, Long>> pInvariants, boolean pInvariantsComplete,
        List<Map<String, Long>> tInvariants, boolean tInvariantsComplete,
        Optional<Boolean> structurallyBounded, Map<String, Long> structuralBounds) {

    public static final String BINARY_ABSTRACTION = "binary semantics (the dispatcher's firing rule); guards and"
            + " triggers are abstracted as nondeterministic choice, so some reported sequences may be impossible"
            + " at run time and some reachable-looking markings unreachable";
    public static final String PT_ABSTRACTION = "place/transition semantics (integer markings, arc weights);"
            + " guards and triggers, if any, are abstracted as nondeterministic choice";

    /** Whether the analysis was stopped on request ({@link Analyzer.Options#cancelled()} or an interrupt). */
    public boolean cancelled() {
        return !complete && Analyzer.CANCELLED.equals(stopReason);
    }

    /** One line per problem found: the reasons for exit status 1. Warnings (races) are not problems. */
    public List<String> problems() {
        List<String> out = new ArrayList<>();
        for (Witness d : deadlocks) {
            out.add("deadlock (not a proper ending) at " + d.marking() + " after " + d.sequence());
        }
        if (deadlockCount > deadlocks.size()) {
            out.add((deadlockCount - deadlocks.size()) + " more deadlocks");
        }
        deadTransitions.filter(l -> !l.isEmpty()).ifPresent(l -> out.add("dead transitions (never enabled): " + l));
        if (properEndingAlwaysReachable.equals(Optional.of(false))) {
            out.add("no proper ending is reachable from " + noEndingWitness.map(Witness::marking).orElse(Map.of())
                    + " (reached by " + noEndingWitness.map(Witness::sequence).orElse(List.of()) + ")");
        }
        if (safe.equals(Optional.of(false))) {
            out.add("not 1-safe: " + unsafeWitness.map(w -> w.marking() + " after " + w.sequence()).orElse(""));
        }
        if (bounded.equals(Optional.of(false))) {
            out.add("unbounded: " + unboundedWitness.map(w -> "repeat the tail of " + w.sequence()).orElse(""));
        }
        out.addAll(subnetProblems);
        return out;
    }

    public boolean hasProblems() {
        return !problems().isEmpty();
    }
}
