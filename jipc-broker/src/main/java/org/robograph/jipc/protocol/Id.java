package org.robograph.jipc.protocol;

import java.util.Objects;

/**
 * A client-chosen identifier ({@code mid}, {@code qid}) exactly as it was sent: JSON string or JSON integer,
 * so that the broker can echo it back with the same JSON type.
 */
public record Id(String text, boolean numeric) {
    public Id {
        Objects.requireNonNull(text, "text");
    }

    /** A string identifier. */
    public static Id of(String text) {
        return new Id(text, false);
    }

    /** A numeric identifier. */
    public static Id of(long number) {
        return new Id(Long.toString(number), true);
    }

    @Override
    public String toString() {
        return text;
    }
}
