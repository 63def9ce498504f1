package org.robograph.jipc.client;

import java.util.Map;
import java.util.Objects;
import java.util.Optional;

/** A message to publish: its type, data and, optionally, the receiver name or pattern. */
public record Publication(String type, Map<String, ?> data, Optional<String> to) {
    public Publication {
        Objects.requireNonNull(type, "type");
        Objects.requireNonNull(data, "data");
        Objects.requireNonNull(to, "to");
    }

    /** An unaddressed publication. */
    public static Publication of(String type, Map<String, ?> data) {
        return new Publication(type, data, Optional.empty());
    }

    /** A publication addressed to a name or pattern. */
    public static Publication to(String to, String type, Map<String, ?> data) {
        return new Publication(type, data, Optional.of(to));
    }
}
