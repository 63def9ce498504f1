package org.robograph.ide.editor;

import java.util.Objects;
import java.util.Optional;
import org.robograph.ide.editor.document.ElementKey;

/** One line of the problems panel; {@code element} is what clicking it selects (none for net-level problems). */
public record ProblemRow(Optional<ElementKey> element, String message) {
    public ProblemRow {
        Objects.requireNonNull(element, "element");
        Objects.requireNonNull(message, "message");
    }

    @Override
    public String toString() {
        return message;
    }
}
