package org.robograph.sim.world;

import java.util.List;

/**
 * A person or intruder walking a scripted path: waypoints with times (s), linear in between,
 * standing at the first point before its time and at the last after it, or starting over when
 * {@code loop} is set.
 */
public record ScriptedActor(String name, Kind kind, double radius, boolean loop, List<Waypoint> path) {
    /** People are expected; intruders are what surveillance looks for. */
    public enum Kind { PERSON, INTRUDER }

    /** Where the actor is at {@code time} seconds. */
    public record Waypoint(double time, Vec2 position) {
    }

    public ScriptedActor {
        path = List.copyOf(path);
        if (path.isEmpty()) {
            throw new IllegalArgumentException("actor '" + name + "' needs at least one waypoint");
        }
    }

    public Vec2 positionAt(double time) {
        Waypoint first = path.get(0);
        Waypoint last = path.get(path.size() - 1);
        double t = time;
        if (loop && last.time() > first.time() && t > last.time()) {
            t = first.time() + (t - first.time()) % (last.time() - first.time());
        }
        if (t <= first.time()) {
            return first.position();
        }
        for (int i = 1; i < path.size(); i++) {
            Waypoint b = path.get(i);
            if (t <= b.time()) {
                Waypoint a = path.get(i - 1);
                double k = (t - a.time()) / (b.time() - a.time());
                return a.position().plus(b.position().minus(a.position()).times(k));
            }
        }
        return last.position();
    }
}
