package org.robograph.ide.canvas;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import javafx.scene.canvas.Canvas;
import javafx.scene.layout.Pane;
import org.robograph.ide.editor.document.Edits;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.nets.model.PetriNet;

/**
 * A read-only drawing of a net with a marking overlay (blue marks, the last fired transition outlined),
 * fitted to its size: what the monitor and the play-logger show in an instance's tab.
 */
public final class MarkedNetPane extends Pane {
    private final Canvas canvas = new Canvas(600, 400);
    private final RenderOverlay overlay = new RenderOverlay();
    private final NetRenderer renderer = new NetRenderer();
    private final Viewport viewport = new Viewport();
    private NetDocument doc;

    public MarkedNetPane() {
        getChildren().add(canvas);
        canvas.widthProperty().bind(widthProperty());
        canvas.heightProperty().bind(heightProperty());
        canvas.widthProperty().addListener((o, a, b) -> draw());
        canvas.heightProperty().addListener((o, a, b) -> draw());
        overlay.showGrid = false;
        overlay.playedMarkingActive = true;
        setMinSize(100, 100);
    }

    /** Sets the net (laid out when it has no positions); nothing is drawn before. */
    public void setNet(PetriNet net) {
        doc = NetDocument.fromNet(net);
        if (doc.hasUnpositionedNodes()) {
            Edits.reposition("layout", Map.of(), AutoLayout.layout(doc), Map.of(), Map.of()).apply(doc);
        }
        draw();
    }

    public boolean hasNet() {
        return doc != null;
    }

    public void show(Collection<String> marking, String firedTransition) {
        overlay.playedMarking.clear();
        overlay.playedMarking.addAll(marking);
        overlay.firedTransition = firedTransition;
        draw();
    }

    /** The overlay as drawn (for tests). */
    public RenderOverlay overlay() {
        return overlay;
    }

    private void draw() {
        if (doc == null || canvas.getWidth() < 2 || canvas.getHeight() < 2) {
            return;
        }
        List<NetNode> nodes = new ArrayList<>(doc.places());
        nodes.addAll(doc.transitions());
        if (!nodes.isEmpty()) {
            double minX = Double.MAX_VALUE;
            double minY = Double.MAX_VALUE;
            double maxX = -Double.MAX_VALUE;
            double maxY = -Double.MAX_VALUE;
            for (NetNode n : nodes) {
                minX = Math.min(minX, n.x());
                minY = Math.min(minY, n.y());
                maxX = Math.max(maxX, n.x());
                maxY = Math.max(maxY, n.y());
            }
            viewport.fit(minX - 40, minY - 40, maxX + 40, maxY + 40, canvas.getWidth(), canvas.getHeight());
        }
        renderer.draw(doc, viewport, canvas.getWidth(), canvas.getHeight(), overlay,
                new FxCanvasSurface(canvas.getGraphicsContext2D()));
    }
}
