package org.robograph.sim.world;

import java.util.List;
import java.util.Optional;

/**
 * An immutable map: bounds (0,0)..(width,height) in metres, wall segments (doors already cut
 * out), doors, named points and scripted actors. Read one with {@link WorldReader}.
 */
public record World(String name, double width, double height, List<Segment> walls, List<Door> doors,
                    List<NamedPoint> points, List<ScriptedActor> actors) {
    public World {
        walls = List.copyOf(walls);
        doors = List.copyOf(doors);
        points = List.copyOf(points);
        actors = List.copyOf(actors);
    }

    public Optional<NamedPoint> point(String name) {
        return points.stream().filter(p -> p.name().equals(name)).findFirst();
    }

    public List<NamedPoint> points(NamedPoint.Kind kind) {
        return points.stream().filter(p -> p.kind() == kind).toList();
    }

    public Optional<Door> door(String name) {
        return doors.stream().filter(d -> d.name().equals(name)).findFirst();
    }

    public boolean contains(Vec2 p) {
        return p.x() >= 0 && p.y() >= 0 && p.x() <= width && p.y() <= height;
    }

    /** Distance from {@code p} to the nearest wall. */
    public double clearance(Vec2 p) {
        double d = Double.POSITIVE_INFINITY;
        for (Segment s : walls) {
            d = Math.min(d, s.distanceTo(p));
        }
        return d;
    }
}
