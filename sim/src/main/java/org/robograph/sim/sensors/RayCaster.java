package org.robograph.sim.sensors;

import java.util.ArrayList;
import java.util.List;
import org.robograph.sim.world.Segment;
import org.robograph.sim.world.SimWorld;
import org.robograph.sim.world.Vec2;

/** Casts rays in a {@link SimWorld} against walls, run-time obstacles and, optionally, people. */
public final class RayCaster {
    private RayCaster() {
    }

    /** Distance to the first thing hit, or {@link Double#POSITIVE_INFINITY} within {@code maxRange}. */
    public static double cast(SimWorld world, double ox, double oy, double angle, double maxRange, boolean people) {
        return cast(world, world.walls(), ox, oy, angle, maxRange, people);
    }

    /** As {@link #cast(SimWorld, double, double, double, double, boolean)}, against a pre-selected list of walls. */
    static double cast(SimWorld world, List<Segment> walls, double ox, double oy, double angle, double maxRange, boolean people) {
        double dx = Math.cos(angle);
        double dy = Math.sin(angle);
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0, n = walls.size(); i < n; i++) {
            double t = walls.get(i).rayDistance(ox, oy, dx, dy);
            if (t < best) {
                best = t;
            }
        }
        for (SimWorld.Obstacle o : world.obstacles()) {
            best = Math.min(best, circle(ox, oy, dx, dy, o.center(), o.radius()));
        }
        if (people) {
            for (SimWorld.ActorState a : world.actors()) {
                best = Math.min(best, circle(ox, oy, dx, dy, a.position(), a.radius()));
            }
        }
        return best <= maxRange ? best : Double.POSITIVE_INFINITY;
    }

    /** Distance to the nearest wall along a unit direction. */
    public static double castWalls(SimWorld world, double ox, double oy, double dx, double dy) {
        double best = Double.POSITIVE_INFINITY;
        for (Segment s : world.walls()) {
            double t = s.rayDistance(ox, oy, dx, dy);
            if (t < best) {
                best = t;
            }
        }
        return best;
    }

    /** The walls that come within {@code range} of {@code (x, y)}: the only ones rays from there can hit. */
    static List<Segment> wallsNear(SimWorld world, double x, double y, double range) {
        List<Segment> near = new ArrayList<>();
        Vec2 c = new Vec2(x, y);
        for (Segment s : world.walls()) {
            if (s.distanceTo(c) <= range) {
                near.add(s);
            }
        }
        return near;
    }

    /** Distance along a ray to a circle, infinite if it misses; zero if the origin is inside. */
    static double circle(double ox, double oy, double dx, double dy, Vec2 c, double r) {
        double fx = ox - c.x();
        double fy = oy - c.y();
        double b = fx * dx + fy * dy;
        double cc = fx * fx + fy * fy - r * r;
        if (cc <= 0) {
            return 0;
        }
        double disc = b * b - cc;
        if (disc < 0 || b > 0) {
            return Double.POSITIVE_INFINITY;
        }
        return -b - Math.sqrt(disc);
    }
}
