package org.robograph.agent.nav;

import java.util.List;
import java.util.Optional;

/**
 * The answer of the planner: a path of waypoints from the start to the goal, or to the free point
 * nearest to a goal that lies in an obstacle ({@code exact} false), or none with the reason.
 */
public record Plan(boolean found, boolean exact, List<Point> path, double length, Optional<String> reason) {
    public Plan {
        path = List.copyOf(path);
    }

    public static Plan none(String reason) {
        return new Plan(false, false, List.of(), 0, Optional.of(reason));
    }
}
