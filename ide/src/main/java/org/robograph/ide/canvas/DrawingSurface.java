package org.robograph.ide.canvas;

/**
 * What {@link NetRenderer} draws on, in screen coordinates: a JavaFX canvas, an SVG document, or a
 * counting stub in tests. Kept tiny so that every output draws exactly the same picture.
 */
public interface DrawingSurface {
    void clear(double width, double height);

    void stroke(Ink ink, double lineWidth, boolean dashed);

    void fill(Ink ink);

    void line(double x1, double y1, double x2, double y2);

    void strokeCircle(double cx, double cy, double r);

    void fillCircle(double cx, double cy, double r);

    void strokeRect(double x, double y, double w, double h);

    void fillRect(double x, double y, double w, double h);

    /** A filled polygon of the first {@code n} points. */
    void fillPolygon(double[] xs, double[] ys, int n);

    /** Text with its baseline at {@code y}, starting at {@code x}. */
    void text(String text, double x, double y, double size);
}
