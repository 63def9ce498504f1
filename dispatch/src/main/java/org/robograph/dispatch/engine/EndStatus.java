package org.robograph.dispatch.engine;

import java.util.Locale;

/** How an instance ended, as {@code End_Petri_Net.status}. */
public enum EndStatus {
    OK, CANCELLED, ERROR;

    public String wireName() {
        return name().toLowerCase(Locale.ROOT);
    }
}
