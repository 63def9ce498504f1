package org.robograph.ide.playback;

import javafx.scene.canvas.Canvas;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.paint.Color;

/**
 * The event markers under the timeline slider: a thin strip with one tick per pixel column that holds a
 * start (green), an end (blue), a refusal (red) or a log line (grey), from {@link PlaybackViewModel#markers}.
 */
final class TimelineMarks extends Canvas {
    static final double HEIGHT = 8;
    private final PlaybackViewModel vm;

    TimelineMarks(PlaybackViewModel vm) {
        super(0, HEIGHT);
        this.vm = vm;
        setId("play-markers");
        widthProperty().addListener((o, a, w) -> redraw());
    }

    void redraw() {
        GraphicsContext g = getGraphicsContext2D();
        double w = getWidth();
        g.clearRect(0, 0, w, HEIGHT);
        int columns = (int) Math.floor(w);
        for (TimelineMarker m : vm.markers(columns)) {
            g.setFill(color(m.kind()));
            g.fillRect(m.bucket(), 0, 1.5, HEIGHT);
        }
    }

    static Color color(EventKind k) {
        return switch (k) {
            case STARTED -> Color.web("#16a34a");
            case ENDED -> Color.web("#2563eb");
            case REJECTED -> Color.web("#dc2626");
            default -> Color.web("#9ca3af");
        };
    }
}
