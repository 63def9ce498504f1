package org.robograph.ide.canvas;

/** The few colours a net is drawn with; surfaces map each to their own paint once. */
public enum Ink {
    BACKGROUND(0xFFFFFFFF),
    GRID(0xFFEDEFF2),
    OUTLINE(0xFF1F2937),
    PLACE_FILL(0xFFFFFFFF),
    FINAL(0xFFD62828),
    FINAL_FILL(0xFFFDECEC),
    TRANSITION(0xFF1F2937),
    MARK(0xFF111111),
    ARC(0xFF4B5563),
    READ_ARC(0xFF2563EB),
    INHIBITOR_ARC(0xFF9333EA),
    LABEL(0xFF111827),
    DETAIL(0xFF6B7280),
    SELECTION(0xFF0EA5E9),
    SELECTION_BOX(0x330EA5E9),
    PROBLEM(0xFFE11D48),
    HIGHLIGHT(0xFFF59E0B),
    PLAYED_MARK(0xFF2563EB);

    private final int argb;

    Ink(int argb) {
        this.argb = argb;
    }

    public int argb() {
        return argb;
    }

    /** {@code #rrggbb}. */
    public String hex() {
        return String.format("#%06x", argb & 0xFFFFFF);
    }

    public double opacity() {
        return ((argb >>> 24) & 0xFF) / 255.0;
    }
}
