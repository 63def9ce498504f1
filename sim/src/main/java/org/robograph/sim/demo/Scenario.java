package org.robograph.sim.demo;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.nets.model.PetriNet;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.Vec2;
import org.robograph.sim.world.World;

/** What a demo scenario fixes: the world, the robots and where they start, their routes, and the fleet task. */
public interface Scenario {
    String name();

    World world();

    List<String> robots();

    Map<String, Pose> starts();

    /** The points each robot is meant to visit, in order (patrol route, tour stands). */
    Map<String, List<NamedPoint>> routes();

    /** The fleet-level net {@code fleet/dispatch} runs, and its arguments. */
    PetriNet fleetNet();

    Map<String, Object> fleetArgs();

    /** Whether the run ends when the fleet task ends (a tour), rather than at the duration or Ctrl-C. */
    boolean endsWithFleetTask();

    /** The point of {@code robot}'s route, or else of any route (one taken over), within {@code radius} of (x, y). */
    default Optional<String> routePointNear(String robot, double x, double y, double radius) {
        Vec2 at = new Vec2(x, y);
        return routes().getOrDefault(robot, List.of()).stream()
                .filter(p -> p.position().distanceTo(at) <= radius).map(NamedPoint::name).findFirst()
                .or(() -> routes().values().stream().flatMap(List::stream)
                        .filter(p -> p.position().distanceTo(at) <= radius).map(NamedPoint::name).findFirst());
    }

    /** The named point of the world nearest to (x, y), for status lines. */
    default String nearestPoint(double x, double y) {
        NamedPoint best = null;
        double bd = Double.MAX_VALUE;
        for (NamedPoint p : world().points()) {
            double d = p.position().distanceTo(new Vec2(x, y));
            if (d < bd) {
                bd = d;
                best = p;
            }
        }
        return best == null ? "?" : best.name();
    }
}
