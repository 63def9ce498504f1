package org.robograph.ide.playback;

/**
 * A mark on the timeline slider: the pixel column (bucket) it falls in, what happened there (the most
 * telling kind when several events share the column) and the first such event.
 */
public record TimelineMarker(int bucket, EventKind kind, int event) {
    /** Which kind wins a shared column: refusals, then ends, starts, log lines. */
    static int rank(EventKind k) {
        return switch (k) {
            case REJECTED -> 4;
            case ENDED -> 3;
            case STARTED -> 2;
            case LOG -> 1;
            default -> 0;
        };
    }
}
