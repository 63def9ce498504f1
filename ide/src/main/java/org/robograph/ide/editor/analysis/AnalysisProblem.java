package org.robograph.ide.editor.analysis;

import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.robograph.ide.editor.document.ElementKey;

/**
 * One row of the Analysis panel: what the analyzer found, the elements to highlight and the firing
 * sequence (transition ids from the initial marking, possibly empty) that reaches it.
 *
 * @param marking the marking the sequence reaches (place id to tokens); empty when there is no witness
 */
public record AnalysisProblem(Kind kind, Severity severity, String title, List<ElementKey> elements,
                              List<String> sequence, Map<String, Long> marking) {
    /** What was found; {@code INCOMPLETE} says that the others may be missing. */
    public enum Kind { DEADLOCK, MORE_DEADLOCKS, DEAD_TRANSITION, NO_PROPER_ENDING, NOT_SAFE, UNBOUNDED, RACE,
        SUBNET_CALL, INCOMPLETE, FAILED }

    /** Problems make {@code robograph analyze} exit 1; warnings (races, an incomplete run) do not. */
    public enum Severity { PROBLEM, WARNING }

    public AnalysisProblem {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(severity, "severity");
        Objects.requireNonNull(title, "title");
        elements = List.copyOf(elements);
        sequence = List.copyOf(sequence);
        marking = Map.copyOf(marking);
    }

    /** Whether the problem comes with a reachable marking and a sequence to play (possibly of no firing). */
    public boolean hasWitness() {
        return switch (kind) {
            case DEADLOCK, NO_PROPER_ENDING, NOT_SAFE, UNBOUNDED, RACE -> true;
            default -> false;
        };
    }

    @Override
    public String toString() {
        return (severity == Severity.WARNING ? "Warning: " : "") + title;
    }
}
