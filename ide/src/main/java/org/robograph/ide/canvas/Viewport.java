package org.robograph.ide.canvas;

/** Zoom and pan: {@code screen = world * scale + translate}. */
public final class Viewport {
    public static final double MIN_SCALE = 0.05;
    public static final double MAX_SCALE = 5;
    private double scale = 1;
    private double tx;
    private double ty;

    public double scale() {
        return scale;
    }

    public double tx() {
        return tx;
    }

    public double ty() {
        return ty;
    }

    public double toScreenX(double wx) {
        return wx * scale + tx;
    }

    public double toScreenY(double wy) {
        return wy * scale + ty;
    }

    public double toWorldX(double sx) {
        return (sx - tx) / scale;
    }

    public double toWorldY(double sy) {
        return (sy - ty) / scale;
    }

    public void panBy(double dsx, double dsy) {
        tx += dsx;
        ty += dsy;
    }

    public void set(double scale, double tx, double ty) {
        this.scale = clamp(scale);
        this.tx = tx;
        this.ty = ty;
    }

    /** Zooms by {@code factor} keeping the world point under (sx, sy) in place. */
    public void zoomAt(double sx, double sy, double factor) {
        double wx = toWorldX(sx);
        double wy = toWorldY(sy);
        scale = clamp(scale * factor);
        tx = sx - wx * scale;
        ty = sy - wy * scale;
    }

    /** Fits the world box into a screen of the given size, with a margin. */
    public void fit(double minX, double minY, double maxX, double maxY, double width, double height) {
        double margin = 40;
        double w = Math.max(1, maxX - minX);
        double h = Math.max(1, maxY - minY);
        double s = clamp(Math.min(1.5, Math.min((width - 2 * margin) / w, (height - 2 * margin) / h)));
        set(s, (width - w * s) / 2 - minX * s, (height - h * s) / 2 - minY * s);
    }

    private static double clamp(double s) {
        return Math.max(MIN_SCALE, Math.min(MAX_SCALE, s));
    }
}
