package org.robograph.ide.editor.analysis;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.robograph.ide.editor.analysis.AnalysisProblem.Kind;
import org.robograph.ide.editor.analysis.AnalysisProblem.Severity;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.nets.analysis.AnalysisReport;
import org.robograph.nets.analysis.Race;
import org.robograph.nets.analysis.Witness;

/** Turns an {@link AnalysisReport} into the rows of the Analysis panel, in the order of the report's problems. */
final class AnalysisProblems {
    private AnalysisProblems() {
    }

    static List<AnalysisProblem> of(AnalysisReport r) {
        List<AnalysisProblem> out = new ArrayList<>();
        if (!r.complete()) {
            out.add(new AnalysisProblem(Kind.INCOMPLETE, Severity.WARNING,
                    "Exploration incomplete (" + r.stopReason() + ") after " + r.states()
                            + " states: only what was found is listed, more problems may exist",
                    List.of(), List.of(), Map.of()));
        }
        for (Witness d : r.deadlocks()) {
            out.add(witnessed(Kind.DEADLOCK, Severity.PROBLEM, "Deadlock (not a proper ending) with "
                    + places(d) + " marked, after " + steps(d), d, List.of()));
        }
        if (r.deadlockCount() > r.deadlocks().size()) {
            out.add(new AnalysisProblem(Kind.MORE_DEADLOCKS, Severity.PROBLEM,
                    (r.deadlockCount() - r.deadlocks().size()) + " more deadlocks (not listed)",
                    List.of(), List.of(), Map.of()));
        }
        r.deadTransitions().orElse(List.of()).forEach(t -> out.add(new AnalysisProblem(Kind.DEAD_TRANSITION,
                Severity.PROBLEM, "Transition '" + t + "' can never fire (enabled in no reachable marking)",
                List.of(ElementKey.transition(t)), List.of(), Map.of())));
        if (r.properEndingAlwaysReachable().equals(java.util.Optional.of(false))) {
            r.noEndingWitness().ifPresent(w -> out.add(witnessed(Kind.NO_PROPER_ENDING, Severity.PROBLEM,
                    "Proper ending not always reachable: none is reachable from " + places(w)
                            + " marked, reached after " + steps(w), w, List.of())));
        }
        if (r.safe().equals(java.util.Optional.of(false))) {
            r.unsafeWitness().ifPresent(w -> out.add(witnessed(Kind.NOT_SAFE, Severity.PROBLEM,
                    "Not 1-safe: a place holds two tokens after " + steps(w), w, List.of())));
        }
        if (r.bounded().equals(java.util.Optional.of(false))) {
            r.unboundedWitness().ifPresent(w -> out.add(witnessed(Kind.UNBOUNDED, Severity.PROBLEM,
                    "Unbounded: repeating the tail of " + steps(w) + " adds tokens forever", w, List.of())));
        }
        for (String s : r.subnetProblems()) {
            out.add(new AnalysisProblem(Kind.SUBNET_CALL, Severity.PROBLEM, "Sub-net call: " + s,
                    List.of(), List.of(), Map.of()));
        }
        for (Race race : r.races()) {
            out.add(witnessed(Kind.RACE, Severity.WARNING, "Race: '" + race.first() + "' and '" + race.second()
                    + "' both wait on " + race.trigger() + (race.conflict() ? " and share an input place" : "")
                    + (race.guarded() ? " (both guarded: check that the guards exclude each other)" : "")
                    + ", enabled together after " + steps(race.witness()), race.witness(),
                    List.of(ElementKey.transition(race.first()), ElementKey.transition(race.second()))));
        }
        return out;
    }

    private static AnalysisProblem witnessed(Kind kind, Severity severity, String title, Witness w,
                                             List<ElementKey> transitions) {
        List<ElementKey> elements = new ArrayList<>(transitions);
        w.marking().keySet().forEach(p -> elements.add(ElementKey.place(p)));
        return new AnalysisProblem(kind, severity, title, elements, w.sequence(), w.marking());
    }

    private static String places(Witness w) {
        return w.marking().isEmpty() ? "nothing" : String.join(", ", w.marking().keySet());
    }

    private static String steps(Witness w) {
        return w.sequence().isEmpty() ? "no firing" : String.join(" \u2192 ", w.sequence());
    }
}
