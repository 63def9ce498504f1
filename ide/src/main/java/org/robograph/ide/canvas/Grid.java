package org.robograph.ide.canvas;

/** Snapping to the editor grid. */
public final class Grid {
    public static final double SIZE = 10;

    private Grid() {
    }

    public static double snap(double v) {
        return snap(v, SIZE);
    }

    public static double snap(double v, double size) {
        return Math.round(v / size) * size;
    }
}
