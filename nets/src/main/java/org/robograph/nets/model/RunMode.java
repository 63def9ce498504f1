package org.robograph.nets.model;

import java.util.Locale;
import java.util.Optional;

/** How a task shares its dispatcher: serial tasks take turns, parallel tasks start at once. */
public enum RunMode {
    SERIAL, PARALLEL;

    public String xmlName() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static Optional<RunMode> fromXmlName(String name) {
        for (RunMode m : values()) {
            if (m.xmlName().equals(name)) {
                return Optional.of(m);
            }
        }
        return Optional.empty();
    }
}
