package org.robograph.ide.canvas;

import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;

/** Sizes of the drawn shapes (world units) and the geometry that depends on them. */
public final class Shapes {
    public static final double PLACE_RADIUS = 16;
    public static final double TRANSITION_HALF_WIDTH = 22;
    public static final double TRANSITION_HALF_HEIGHT = 5;
    public static final double MARK_RADIUS = 5;
    public static final double ARROW_LENGTH = 10;
    public static final double INHIBITOR_RADIUS = 4.5;
    public static final double BEND_RADIUS = 4;

    private Shapes() {
    }

    public static double halfWidth(NetNode n) {
        return n instanceof PlaceNode ? PLACE_RADIUS : TRANSITION_HALF_WIDTH;
    }

    public static double halfHeight(NetNode n) {
        return n instanceof PlaceNode ? PLACE_RADIUS : TRANSITION_HALF_HEIGHT;
    }

    public static boolean contains(NetNode n, double wx, double wy, double tolerance) {
        double dx = wx - n.x();
        double dy = wy - n.y();
        if (n instanceof PlaceNode) {
            double r = PLACE_RADIUS + tolerance;
            return dx * dx + dy * dy <= r * r;
        }
        return Math.abs(dx) <= TRANSITION_HALF_WIDTH + tolerance && Math.abs(dy) <= TRANSITION_HALF_HEIGHT + tolerance;
    }

    /**
     * Where the ray from the centre of {@code n} towards (tx, ty) leaves its outline; written into
     * {@code out[0..1]}, so that drawing loops need not allocate.
     */
    public static void boundaryToward(NetNode n, double tx, double ty, double[] out) {
        double dx = tx - n.x();
        double dy = ty - n.y();
        double len = Math.hypot(dx, dy);
        if (len < 1e-9) {
            out[0] = n.x();
            out[1] = n.y();
            return;
        }
        double t;
        if (n instanceof PlaceNode) {
            t = PLACE_RADIUS / len;
        } else {
            double tw = Math.abs(dx) < 1e-9 ? Double.POSITIVE_INFINITY : TRANSITION_HALF_WIDTH / Math.abs(dx);
            double th = Math.abs(dy) < 1e-9 ? Double.POSITIVE_INFINITY : TRANSITION_HALF_HEIGHT / Math.abs(dy);
            t = Math.min(tw, th);
        }
        t = Math.min(t, 1);
        out[0] = n.x() + dx * t;
        out[1] = n.y() + dy * t;
    }

    /** Distance from (px, py) to the segment (ax, ay)-(bx, by). */
    public static double distanceToSegment(double px, double py, double ax, double ay, double bx, double by) {
        double vx = bx - ax;
        double vy = by - ay;
        double len2 = vx * vx + vy * vy;
        double t = len2 == 0 ? 0 : ((px - ax) * vx + (py - ay) * vy) / len2;
        t = Math.max(0, Math.min(1, t));
        return Math.hypot(px - (ax + t * vx), py - (ay + t * vy));
    }

    /** Whether two nodes' shapes (with a gap) overlap. */
    public static boolean overlap(NetNode a, NetNode b, double gap) {
        return Math.abs(a.x() - b.x()) < halfWidth(a) + halfWidth(b) + gap
                && Math.abs(a.y() - b.y()) < halfHeight(a) + halfHeight(b) + gap;
    }
}
