package org.robograph.nets.xml;

import java.util.Objects;

/** A problem at a place in a source file; {@link #toString()} is the gcc-style line editors understand. */
public record SourceProblem(String source, int line, int column, String message) {
    public SourceProblem {
        Objects.requireNonNull(source, "source");
        Objects.requireNonNull(message, "message");
    }

    /** {@code go_point.net.xml:14:7: arc 'a3' refers to unknown place 'gox'} */
    @Override
    public String toString() {
        return source + ":" + line + ":" + column + ": " + message;
    }
}
