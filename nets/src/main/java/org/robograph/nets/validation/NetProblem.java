package org.robograph.nets.validation;

import java.util.Objects;

/**
 * A semantic error in a net. The message names the element ({@code arc 'a3' refers to unknown place
 * 'gox'}). {@code occurrence} tells which of several elements sharing the same reference is meant
 * (0 = the first declared; a duplicate id is reported on occurrence 1, 2, ...), so that the XML reader
 * can point at the right line.
 */
public record NetProblem(ElementRef element, String message, int occurrence) {
    public NetProblem {
        Objects.requireNonNull(element, "element");
        Objects.requireNonNull(message, "message");
        if (occurrence < 0) {
            throw new IllegalArgumentException("negative occurrence " + occurrence);
        }
    }

    public NetProblem(ElementRef element, String message) {
        this(element, message, 0);
    }

    @Override
    public String toString() {
        return message;
    }
}
