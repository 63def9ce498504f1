package org.robograph.ide.editor;

import javafx.scene.canvas.Canvas;
import javafx.scene.input.MouseButton;
import javafx.scene.input.MouseEvent;
import javafx.scene.input.ScrollEvent;
import javafx.scene.layout.Region;
import org.robograph.ide.canvas.FxCanvasSurface;
import org.robograph.ide.canvas.NetRenderer;

/**
 * The drawing area: one JavaFX {@link Canvas} the size of the region, redrawn by {@link NetRenderer}
 * when the view model asks. Mouse and wheel events go to {@link NetCanvasViewModel} unchanged.
 */
public final class NetCanvasView extends Region {
    private final NetCanvasViewModel vm;
    private final Canvas canvas = new Canvas();
    private final NetRenderer renderer = new NetRenderer();
    private final FxCanvasSurface surface;
    private long lastDrawNanos;
    private boolean redrawPending;

    public NetCanvasView(NetCanvasViewModel vm) {
        this.vm = vm;
        this.surface = new FxCanvasSurface(canvas.getGraphicsContext2D());
        setId("net-canvas");
        getChildren().add(canvas);
        setMinSize(200, 150);
        setFocusTraversable(true);
        vm.repaintProperty().addListener((o, a, b) -> scheduleRedraw());
        widthProperty().addListener((o, a, b) -> scheduleRedraw());
        heightProperty().addListener((o, a, b) -> scheduleRedraw());
        addEventHandler(MouseEvent.MOUSE_PRESSED, e -> {
            requestFocus();
            vm.press(e.getX(), e.getY(), e.getButton() != MouseButton.PRIMARY, e.isShiftDown(), e.getClickCount());
        });
        addEventHandler(MouseEvent.MOUSE_DRAGGED, e -> vm.drag(e.getX(), e.getY()));
        addEventHandler(MouseEvent.MOUSE_RELEASED, e -> vm.release(e.getX(), e.getY(), e.isShiftDown()));
        addEventHandler(ScrollEvent.SCROLL, e -> vm.scroll(e.getX(), e.getY(), e.getDeltaY()));
    }

    @Override
    protected void layoutChildren() {
        canvas.setWidth(getWidth());
        canvas.setHeight(getHeight());
    }

    /** Coalesces the many repaint requests of one event into one drawing, before the next frame. */
    private void scheduleRedraw() {
        if (!redrawPending) {
            redrawPending = true;
            javafx.application.Platform.runLater(() -> {
                redrawPending = false;
                redraw();
            });
        }
    }

    /** Draws the document now; the time it took is {@link #lastDrawNanos()}. */
    public void redraw() {
        if (vm.document() == null) {
            return;
        }
        long t0 = System.nanoTime();
        renderer.draw(vm.document(), vm.viewport(), canvas.getWidth(), canvas.getHeight(), vm.overlay(), surface);
        lastDrawNanos = System.nanoTime() - t0;
    }

    public long lastDrawNanos() {
        return lastDrawNanos;
    }

    public NetRenderer renderer() {
        return renderer;
    }

    public Canvas canvas() {
        return canvas;
    }
}
