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

    /**
     * The simulator on the class path, if any; failing that, in a source checkout (this class loaded from
     * {@code robot-agent/target/classes}), the sibling {@code sim} module's build output, so that
     * {@code ./robograph agent --sim} works although the launcher puts only this module on the class path.
     */
    static Optional<SimulatorSupport> find() {
        Optional<SimulatorSupport> s = ServiceLoader.load(SimulatorSupport.class).findFirst();
        if (s.isPresent()) {
            return s;
        }
        return siblingSimLoader().flatMap(l -> ServiceLoader.load(SimulatorSupport.class, l).findFirst());
    }

    private static Optional<ClassLoader> siblingSimLoader() {
        try {
            var source = SimulatorSupport.class.getProtectionDomain().getCodeSource();
            if (source == null) {
                return Optional.empty();
            }
            java.nio.file.Path classes = java.nio.file.Path.of(source.getLocation().toURI());
            if (!classes.endsWith(java.nio.file.Path.of("robot-agent", "target", "classes"))) {
                return Optional.empty();
            }
            java.nio.file.Path target = classes.getParent().getParent().getParent().resolve("sim").resolve("target");
            if (!java.nio.file.Files.isDirectory(target.resolve("classes"))) {
                return Optional.empty();
            }
            java.util.List<java.net.URL> urls = new java.util.ArrayList<>();
            urls.add(target.resolve("classes").toUri().toURL());
            java.nio.file.Path cp = target.resolve("runtime.classpath");
            if (java.nio.file.Files.isRegularFile(cp)) {
                for (String entry : java.nio.file.Files.readString(cp).strip().split(java.io.File.pathSeparator)) {
                    if (!entry.isBlank()) {
                        urls.add(java.nio.file.Path.of(entry).toUri().toURL());
                    }
                }
            }
            return Optional.of(new java.net.URLClassLoader(urls.toArray(java.net.URL[]::new), SimulatorSupport.class.getClassLoader()));
        } catch (Exception e) {
            return Optional.empty();
        }
    }
}
