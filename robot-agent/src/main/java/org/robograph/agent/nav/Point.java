package org.robograph.agent.nav;

/** A point on the map, metres. */
public record Point(double x, double y) {
    public double distanceTo(Point o) {
        return Math.hypot(x - o.x, y - o.y);
    }

    public double distanceTo(double px, double py) {
        return Math.hypot(x - px, y - py);
    }
}
