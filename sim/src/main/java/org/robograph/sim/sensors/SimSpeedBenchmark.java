package org.robograph.sim.sensors;

import java.io.IOException;
import org.robograph.sim.world.SimRobot;
import org.robograph.sim.world.SimWorld;
import org.robograph.sim.world.WorldFormatException;
import org.robograph.sim.world.WorldReader;

/**
 * Prints how many simulated seconds one robot in the office world runs per wall second, stepping
 * at 100 Hz and reading a 16-sonar ring every step. {@code ./robograph bench sim} calls it.
 * Argument: wall seconds to measure (default 3), after one second of warm-up.
 */
public final class SimSpeedBenchmark {
    private SimSpeedBenchmark() {
    }

    public static void main(String[] args) throws IOException, WorldFormatException {
        double seconds = args.length > 0 ? Double.parseDouble(args[0]) : 3;
        Result warm = run(1);
        Result r = run(seconds);
        System.out.printf("sim: %.0f simulated s per wall s, %.0f per CPU s of the stepping thread (1 robot, 100 Hz steps,"
                + " 16-sonar ring x 5 rays per step, office world; %d steps in %.2f s; warm-up %.0f)%n",
                r.ratio(), r.cpuRatio(), r.steps, r.wallSeconds, warm.ratio());
    }

    /** Simulated vs wall time over about {@code wallSeconds}. */
    public static Result run(double wallSeconds) throws IOException, WorldFormatException {
        SimWorld world = new SimWorld(new WorldReader().readResource("worlds/office.yaml"));
        SimRobot robot = world.addRobotAt("r1", "corridor_west");
        SonarRing sonar = SonarRing.standard(42);
        double dt = 0.01;
        long steps = 0;
        double sink = 0;
        var threads = java.lang.management.ManagementFactory.getThreadMXBean();
        long cpuStart = threads.getCurrentThreadCpuTime();
        long start = System.nanoTime();
        long end = start + (long) (wallSeconds * 1e9);
        long now = start;
        while (now < end) {
            for (int i = 0; i < 100; i++) {
                robot.commandVelocity(0.3, robot.bumperPressed() ? 1.0 : 0.2);
                world.step(dt);
                sink += sonar.read(world, robot.pose())[0];
                steps++;
            }
            now = System.nanoTime();
        }
        double wall = (now - start) / 1e9;
        if (sink == 42.4242) {
            System.out.print("");
        }
        double cpu = (threads.getCurrentThreadCpuTime() - cpuStart) / 1e9;
        return new Result(steps, steps * dt, wall, cpu);
    }

    /** One measurement. */
    public record Result(long steps, double simulatedSeconds, double wallSeconds, double cpuSeconds) {
        public double ratio() {
            return simulatedSeconds / wallSeconds;
        }

        /** Simulated seconds per CPU second: the speed on an idle machine. */
        public double cpuRatio() {
            return simulatedSeconds / cpuSeconds;
        }
    }
}
