package org.robograph.dispatch.engine;

import java.util.Locale;

/** The kinds of {@code Petri_Net_Status}. */
public enum StatusKind {
    QUEUED, STARTED, FIRED, SUSPENDED, RESUMED, ENDED, DEQUEUED;

    public String wireName() {
        return name().toLowerCase(Locale.ROOT);
    }
}
