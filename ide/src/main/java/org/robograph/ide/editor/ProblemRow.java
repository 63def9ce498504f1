package org.robograph.ide.editor;

import java.util.Objects;
import java.util.Optional;
import org.robograph.ide.editor.document.ElementKey;

/**
 * One line of the problems panel; {@code element} is what clicking it selects (none for net-level problems).
 * Validation problems are errors; what the bounded analysis on save finds is a warning.
 */
public record ProblemRow(Optional<ElementKey> element, String message, Severity severity) {
    public enum Severity { ERROR, WARNING }

    public ProblemRow {
        Objects.requireNonNull(element, "element");
        Objects.requireNonNull(message, "message");
        Objects.requireNonNull(severity, "severity");
    }

    public ProblemRow(Optional<ElementKey> element, String message) {
        this(element, message, Severity.ERROR);
    }

    @Override
    public String toString() {
        return severity == Severity.WARNING ? "Warning: " + message : message;
    }
}
