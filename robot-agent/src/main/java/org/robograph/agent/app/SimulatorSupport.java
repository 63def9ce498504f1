package org.robograph.agent.app;

import java.util.Optional;
import java.util.ServiceLoader;
import org.robograph.agent.nav.RobotMap;
import org.robograph.agent.nav.RobotPose;

/**
 * What the agent needs from the simulator, found with {@link ServiceLoader} so that the agent does not
 * depend on the simulator module (which depends on it): maps from world files, and an in-process
 * simulated robot for {@code agent --sim WORLD}. The simulator module provides the implementation.
 */
public interface SimulatorSupport {

    /** The navigation map of a world: a YAML file, or the name of a shipped world ({@code office}, {@code exhibition}). */
    RobotMap loadMap(String world) throws Exception;

    /** Starts a simulated robot in {@code world}, its {@code robot/sim} client connected to the broker. */
    Simulated start(String world, String robot, Optional<RobotPose> at, double speed, String brokerHost, int brokerPort,
                    Optional<String> token) throws Exception;

    /** A running simulated robot: its CAN bus, time and map, and where it starts. */
    interface Simulated extends AutoCloseable {
        CanNodes can();

        RobotTime time();

        RobotMap map();

        RobotPose start();

        /** Starts stepping the world. */
        void run();

        @Override
        void close();
    }

    /** The simulator on the class path, if any. */
    static Optional<SimulatorSupport> find() {
        return ServiceLoader.load(SimulatorSupport.class).findFirst();
    }
}
