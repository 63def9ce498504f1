package org.robograph.ide.playback;

import org.robograph.dispatch.log.LogLines;

/** What an event of the timeline is, known from the index pass alone: the slider's markers. */
public enum EventKind {
    STARTED, FIRED, ENDED, OTHER_STATUS, SENT, RECEIVED, REJECTED, LOG, OTHER;

    /** Whether the timeline marks it: starts, ends, refusals and log lines (firing is everywhere). */
    public boolean marked() {
        return this == STARTED || this == ENDED || this == REJECTED || this == LOG;
    }

    static EventKind of(LogLines line) {
        if (line.isElement("status")) {
            return line.attributeIs("kind", "fired") ? FIRED : line.attributeIs("kind", "started") ? STARTED
                    : line.attributeIs("kind", "ended") ? ENDED : OTHER_STATUS;
        }
        if (line.isElement("sent")) {
            return SENT;
        }
        if (line.isElement("received")) {
            return RECEIVED;
        }
        if (line.isElement("rejected")) {
            return REJECTED;
        }
        return line.isElement("log") ? LOG : OTHER;
    }
}
