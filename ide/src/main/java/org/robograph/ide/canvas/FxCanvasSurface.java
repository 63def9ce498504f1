package org.robograph.ide.canvas;

import java.util.EnumMap;
import java.util.Map;
import javafx.scene.canvas.GraphicsContext;
import javafx.scene.paint.Color;
import javafx.scene.text.Font;

/** A {@link DrawingSurface} over a JavaFX canvas' graphics context; paints and fonts made once. */
public final class FxCanvasSurface implements DrawingSurface {
    private static final double[] DASH = {5, 3};
    private final GraphicsContext g;
    private final Map<Ink, Color> colors = new EnumMap<>(Ink.class);
    private final Font labelFont = Font.font(12);
    private final Font detailFont = Font.font(10);
    private boolean dashed;

    public FxCanvasSurface(GraphicsContext g) {
        this.g = g;
        for (Ink ink : Ink.values()) {
            int c = ink.argb();
            colors.put(ink, Color.rgb((c >>> 16) & 0xFF, (c >>> 8) & 0xFF, c & 0xFF, ink.opacity()));
        }
    }

    @Override
    public void clear(double width, double height) {
        g.setFill(colors.get(Ink.BACKGROUND));
        g.fillRect(0, 0, width, height);
    }

    @Override
    public void stroke(Ink ink, double lineWidth, boolean d) {
        g.setStroke(colors.get(ink));
        g.setLineWidth(lineWidth);
        if (d != dashed) {
            g.setLineDashes(d ? DASH : null);
            dashed = d;
        }
    }

    @Override
    public void fill(Ink ink) {
        g.setFill(colors.get(ink));
    }

    @Override
    public void line(double x1, double y1, double x2, double y2) {
        g.strokeLine(x1, y1, x2, y2);
    }

    @Override
    public void strokeCircle(double cx, double cy, double r) {
        g.strokeOval(cx - r, cy - r, 2 * r, 2 * r);
    }

    @Override
    public void fillCircle(double cx, double cy, double r) {
        g.fillOval(cx - r, cy - r, 2 * r, 2 * r);
    }

    @Override
    public void strokeRect(double x, double y, double w, double h) {
        g.strokeRect(x, y, w, h);
    }

    @Override
    public void fillRect(double x, double y, double w, double h) {
        g.fillRect(x, y, w, h);
    }

    @Override
    public void fillPolygon(double[] xs, double[] ys, int n) {
        g.fillPolygon(xs, ys, n);
    }

    @Override
    public void text(String text, double x, double y, double size) {
        g.setFont(size >= 12 ? labelFont : detailFont);
        g.fillText(text, x, y);
    }
}
