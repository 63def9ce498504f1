package org.robograph.sim.run;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.robograph.agent.app.CanNodes;
import org.robograph.agent.app.RobotTime;
import org.robograph.agent.app.SimulatorSupport;
import org.robograph.agent.nav.RobotMap;
import org.robograph.agent.nav.RobotPose;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.SimClock;
import org.robograph.sim.world.World;
import org.robograph.sim.world.WorldReader;

/** The simulator's side of {@link SimulatorSupport}, registered for {@link java.util.ServiceLoader}. */
public final class SimulatorSupportProvider implements SimulatorSupport {

    /** A world from a YAML file, or a shipped one by name ({@code office}, {@code exhibition}). */
    public static World world(String world) throws Exception {
        Path p = Path.of(world);
        if (Files.isRegularFile(p)) {
            return new WorldReader().read(p);
        }
        String name = world.endsWith(".yaml") ? world : world + ".yaml";
        return new WorldReader().readResource("worlds/" + name);
    }

    @Override
    public RobotMap loadMap(String world) throws Exception {
        return WorldMaps.of(world(world));
    }

    @Override
    public Simulated start(String worldName, String robot, Optional<RobotPose> at, double speed, String brokerHost,
                           int brokerPort, Optional<String> token) throws Exception {
        World world = world(worldName);
        RobotPose start = at.orElseGet(() -> world.points(NamedPoint.Kind.DOCK).stream().findFirst()
                .map(p -> new RobotPose(p.position().x(), p.position().y(), p.heading())).orElse(new RobotPose(1, 1, 0)));
        Simulation sim = new Simulation(world, SimClock.faster(Simulation.epoch(), speed));
        try {
            Simulation.SimulatedRobot r = sim.addRobot(robot, new Pose(start.x(), start.y(), start.theta()));
            sim.connect(brokerHost, brokerPort, token);
            RobotMap map = WorldMaps.of(world);
            return new Simulated() {
                @Override
                public CanNodes can() {
                    return CanNodes.loopback(r.network());
                }

                @Override
                public RobotTime time() {
                    return sim.robotTime();
                }

                @Override
                public RobotMap map() {
                    return map;
                }

                @Override
                public RobotPose start() {
                    return start;
                }

                @Override
                public void run() {
                    sim.start();
                }

                @Override
                public void close() {
                    sim.close();
                }
            };
        } catch (Exception | Error e) {
            sim.close();
            throw e;
        }
    }
}
