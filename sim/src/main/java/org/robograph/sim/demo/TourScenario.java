package org.robograph.sim.demo;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.robograph.nets.model.PetriNet;
import org.robograph.sim.fleet.FleetNets;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.World;

/**
 * The guide robot (the paper's exhibition): the fleet sends the first robot a TOUR of every stand of the
 * world, in the world file's order, each shown with SHOW_POINT; the robots start at the dock, side by side.
 * The run ends when the tour does.
 */
public record TourScenario(World world, List<String> robots, Map<String, Pose> starts, List<NamedPoint> stands)
        implements Scenario {

    public static TourScenario of(World world, int robotCount) {
        List<NamedPoint> stands = world.points(NamedPoint.Kind.STAND);
        if (stands.isEmpty()) {
            throw new IllegalArgumentException("world '" + world.name() + "' has no stands");
        }
        NamedPoint dock = world.points(NamedPoint.Kind.DOCK).stream().findFirst()
                .orElseThrow(() -> new IllegalArgumentException("world '" + world.name() + "' has no dock"));
        List<String> robots = new ArrayList<>();
        Map<String, Pose> starts = new LinkedHashMap<>();
        for (int i = 0; i < robotCount; i++) {
            String r = "r" + (i + 1);
            robots.add(r);
            starts.put(r, new Pose(dock.position().x() + i, dock.position().y(), dock.heading()));
        }
        return new TourScenario(world, List.copyOf(robots), starts, List.copyOf(stands));
    }

    @Override
    public String name() {
        return "tour";
    }

    @Override
    public Map<String, List<NamedPoint>> routes() {
        return Map.of(robots.get(0), stands);
    }

    @Override
    public PetriNet fleetNet() {
        return FleetNets.find("GUIDED_TOUR").orElseThrow();
    }

    @Override
    public Map<String, Object> fleetArgs() {
        List<Object> list = new ArrayList<>();
        for (NamedPoint s : stands) {
            String label = s.name().replaceFirst("^stand_", "").replace('_', ' ');
            list.add(Map.of("x", s.position().x(), "y", s.position().y(), "text", "Welcome to the " + label + " stand."));
        }
        return Map.of("robot", robots.get(0), "stands", list);
    }

    @Override
    public boolean endsWithFleetTask() {
        return true;
    }
}
