package org.robograph.nets.model;

import java.util.Locale;
import java.util.Optional;

/** Normal arcs move marks; read arcs test a place without consuming; inhibitor arcs require it empty. */
public enum ArcKind {
    NORMAL, READ, INHIBITOR;

    public String xmlName() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static Optional<ArcKind> fromXmlName(String name) {
        for (ArcKind k : values()) {
            if (k.xmlName().equals(name)) {
                return Optional.of(k);
            }
        }
        return Optional.empty();
    }
}
