package org.robograph.sim.run;

import java.util.ArrayList;
import java.util.List;
import org.robograph.agent.nav.RobotMap;
import org.robograph.sim.world.Segment;
import org.robograph.sim.world.World;

/** The agent's navigation map of a simulator world: its walls (doors cut out), nothing of the people. */
public final class WorldMaps {
    private WorldMaps() {
    }

    public static RobotMap of(World world) {
        List<RobotMap.Wall> walls = new ArrayList<>();
        for (Segment s : world.walls()) {
            walls.add(new RobotMap.Wall(s.from().x(), s.from().y(), s.to().x(), s.to().y()));
        }
        return new RobotMap(world.width(), world.height(), walls);
    }
}
