package org.robograph.sim.world;

/** A wall segment. */
public record Segment(Vec2 from, Vec2 to) {
    public double length() {
        return from.distanceTo(to);
    }

    /** The point of the segment closest to {@code p}. */
    public Vec2 closestPoint(Vec2 p) {
        Vec2 d = to.minus(from);
        double len2 = d.dot(d);
        if (len2 == 0) {
            return from;
        }
        double t = Math.max(0, Math.min(1, p.minus(from).dot(d) / len2));
        return from.plus(d.times(t));
    }

    public double distanceTo(Vec2 p) {
        return closestPoint(p).distanceTo(p);
    }

    /**
     * Distance along the ray from {@code origin} in unit direction {@code dir} to this segment,
     * or {@link Double#POSITIVE_INFINITY} if it misses.
     */
    public double rayDistance(Vec2 origin, Vec2 dir) {
        return rayDistance(origin.x(), origin.y(), dir.x(), dir.y());
    }

    public double rayDistance(double ox, double oy, double dx, double dy) {
        double ex = to.x() - from.x();
        double ey = to.y() - from.y();
        double denom = dx * ey - dy * ex;
        if (Math.abs(denom) < 1e-12) {
            return Double.POSITIVE_INFINITY;
        }
        double wx = from.x() - ox;
        double wy = from.y() - oy;
        double t = (wx * ey - wy * ex) / denom;
        double u = (wx * dy - wy * dx) / denom;
        return t >= 0 && u >= 0 && u <= 1 ? t : Double.POSITIVE_INFINITY;
    }
}
