package org.robograph.ide.canvas;

import java.util.Locale;

/** A {@link DrawingSurface} that writes SVG 1.1, so the exported picture is the one on screen. */
public final class SvgSurface implements DrawingSurface {
    private final StringBuilder out = new StringBuilder();
    private Ink stroke = Ink.OUTLINE;
    private double lineWidth = 1;
    private boolean dashed;
    private Ink fill = Ink.OUTLINE;
    private double width;
    private double height;

    @Override
    public void clear(double w, double h) {
        out.setLength(0);
        width = w;
        height = h;
        out.append(f("<rect x=\"0\" y=\"0\" width=\"%.1f\" height=\"%.1f\" fill=\"%s\"/>\n", w, h, Ink.BACKGROUND.hex()));
    }

    @Override
    public void stroke(Ink ink, double lw, boolean d) {
        stroke = ink;
        lineWidth = lw;
        dashed = d;
    }

    @Override
    public void fill(Ink ink) {
        fill = ink;
    }

    private String strokeAttrs() {
        return f(" fill=\"none\" stroke=\"%s\"%s stroke-width=\"%.2f\"%s", stroke.hex(), opacity("stroke", stroke),
                lineWidth, dashed ? " stroke-dasharray=\"5,3\"" : "");
    }

    private String fillAttrs() {
        return f(" fill=\"%s\"%s", fill.hex(), opacity("fill", fill));
    }

    private static String opacity(String what, Ink ink) {
        return ink.opacity() < 1 ? f(" %s-opacity=\"%.2f\"", what, ink.opacity()) : "";
    }

    @Override
    public void line(double x1, double y1, double x2, double y2) {
        out.append(f("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\"%s/>\n", x1, y1, x2, y2, strokeAttrs()));
    }

    @Override
    public void strokeCircle(double cx, double cy, double r) {
        out.append(f("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\"%s/>\n", cx, cy, r, strokeAttrs()));
    }

    @Override
    public void fillCircle(double cx, double cy, double r) {
        out.append(f("<circle cx=\"%.1f\" cy=\"%.1f\" r=\"%.1f\"%s/>\n", cx, cy, r, fillAttrs()));
    }

    @Override
    public void strokeRect(double x, double y, double w, double h) {
        out.append(f("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\"%s/>\n", x, y, w, h, strokeAttrs()));
    }

    @Override
    public void fillRect(double x, double y, double w, double h) {
        out.append(f("<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\"%s/>\n", x, y, w, h, fillAttrs()));
    }

    @Override
    public void fillPolygon(double[] xs, double[] ys, int n) {
        out.append("<polygon points=\"");
        for (int i = 0; i < n; i++) {
            out.append(f("%s%.1f,%.1f", i == 0 ? "" : " ", xs[i], ys[i]));
        }
        out.append('"').append(fillAttrs()).append("/>\n");
    }

    @Override
    public void text(String text, double x, double y, double size) {
        out.append(f("<text x=\"%.1f\" y=\"%.1f\" font-family=\"sans-serif\" font-size=\"%.1f\"%s>", x, y, size,
                fillAttrs())).append(escape(text)).append("</text>\n");
    }

    /** The complete SVG document of what was drawn since the last {@link #clear}. */
    public String document() {
        return f("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
                + "width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n", width, height, width, height)
                + out + "</svg>\n";
    }

    static String escape(String s) {
        StringBuilder b = new StringBuilder(s.length());
        for (char c : s.toCharArray()) {
            switch (c) {
                case '<' -> b.append("&lt;");
                case '>' -> b.append("&gt;");
                case '&' -> b.append("&amp;");
                case '"' -> b.append("&quot;");
                default -> {
                    if (c >= 0x20 || c == '\t') {
                        b.append(c);
                    }
                }
            }
        }
        return b.toString();
    }

    private static String f(String format, Object... args) {
        return String.format(Locale.ROOT, format, args);
    }
}
