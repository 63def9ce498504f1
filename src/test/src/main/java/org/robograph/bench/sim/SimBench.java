package org.robograph.bench.sim;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicLong;
import org.robograph.agent.can.LoopbackBusBenchmark;
import org.robograph.agent.can.LoopbackCanBus;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.run.Simulation;
import org.robograph.sim.sensors.SimSpeedBenchmark;
import org.robograph.sim.world.SimClock;
import org.robograph.sim.world.WorldReader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * Simulated seconds per wall second for one robot (goal: at least 200x), and the frame rate the
 * loopback CAN bus sustains. Two simulator rows: the world alone (kinematics and a 16-sonar ring read
 * every 10 ms step, the previous engineer's {@link SimSpeedBenchmark}), and one robot with its five
 * simulated CAN devices on the virtual clock, every frame decoded by an agent-side node, wheel
 * set-points sent at 10 Hz (the simulator's share of a simulated run). CPU seconds of the measuring
 * thread are shown too because the machine may be shared.
 */
@Command(name = "sim", mixinStandardHelpOptions = true,
        description = "Simulator speed (simulated s per wall s, one robot) and loopback CAN frame rate.")
public final class SimBench implements Callable<Integer> {
    @Option(names = "--seconds", defaultValue = "3", description = "wall seconds per measurement (default ${DEFAULT-VALUE})")
    double seconds;

    @Option(names = "--json", paramLabel = "FILE", description = "also write the rows as JSON")
    Path json;

    record Row(String what, double value, String unit, double perCpuSecond, String note) {
    }

    @Override
    public Integer call() throws Exception {
        List<Row> rows = new ArrayList<>();
        SimSpeedBenchmark.run(1);
        SimSpeedBenchmark.Result world = SimSpeedBenchmark.run(seconds);
        rows.add(new Row("world + 16 sonars, 100 Hz steps", world.ratio(), "sim s / wall s", world.cpuRatio(),
                "office world, 1 robot driving"));
        robotWithDevices(1);
        double[] dev = robotWithDevices(seconds);
        rows.add(new Row("1 robot with its CAN devices", dev[0], "sim s / wall s", dev[1],
                String.format(Locale.ROOT, "%.0f frames per simulated s decoded by the agent node", dev[2])));
        LoopbackBusBenchmark.run(1);
        double frames = LoopbackBusBenchmark.run(seconds);
        rows.add(new Row("loopback CAN bus", frames, "frames / s", Double.NaN,
                "8-byte frames, each delivered to 3 listener nodes; a real 1 Mbit/s bus carries <= 7407"));
        System.out.printf(Locale.ROOT, "%-34s %14s %-15s %12s  %s%n", "benchmark", "value", "unit", "per CPU s", "note");
        for (Row r : rows) {
            System.out.printf(Locale.ROOT, "%-34s %14.0f %-15s %12s  %s%n", r.what(), r.value(), r.unit(),
                    Double.isNaN(r.perCpuSecond()) ? "-" : String.format(Locale.ROOT, "%.0f", r.perCpuSecond()), r.note());
        }
        boolean goal = rows.get(1).value() >= 200;
        System.out.printf(Locale.ROOT, "goal >= 200x simulated per wall second for one robot with devices: %s (load average %.1f)%n",
                goal ? "met" : "NOT met", ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage());
        if (json != null) {
            List<Map<String, Object>> out = new ArrayList<>();
            for (Row r : rows) {
                Map<String, Object> m = new LinkedHashMap<>();
                m.put("what", r.what());
                m.put("value", r.value());
                m.put("unit", r.unit());
                m.put("perCpuSecond", Double.isNaN(r.perCpuSecond()) ? null : r.perCpuSecond());
                m.put("note", r.note());
                out.add(m);
            }
            new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValue(json.toFile(), out);
        }
        return 0;
    }

    /** Simulated per wall second, per CPU second, and frames per simulated second. */
    static double[] robotWithDevices(double wallSeconds) throws Exception {
        var world = new WorldReader().readResource("worlds/office.yaml");
        try (Simulation sim = new Simulation(world, SimClock.virtual(Simulation.epoch()))) {
            var robot = sim.addRobot("r1", new Pose(4, 6, 0));
            LoopbackCanBus agent = robot.network().openNode("agent");
            AtomicLong frames = new AtomicLong();
            agent.onReceive(f -> {
                try {
                    DeviceCodec.decode(f);
                    frames.incrementAndGet();
                } catch (Exception e) {
                    throw new IllegalStateException(e);
                }
            });
            var threads = ManagementFactory.getThreadMXBean();
            long cpu0 = threads.getCurrentThreadCpuTime();
            long t0 = System.nanoTime();
            long end = t0 + (long) (wallSeconds * 1e9);
            double start = sim.time();
            int k = 0;
            while (System.nanoTime() < end) {
                boolean bumped = robot.body().bumperPressed();
                agent.send(DeviceCodec.encode(new DeviceMessage.WheelVelocityCommand(bumped ? -200 : 300, bumped ? 200 : 320)));
                sim.runFor(0.1);
                k++;
            }
            double wall = (System.nanoTime() - t0) / 1e9;
            double cpu = (threads.getCurrentThreadCpuTime() - cpu0) / 1e9;
            double simulated = sim.time() - start;
            return new double[] {simulated / wall, simulated / cpu, frames.get() / simulated};
        }
    }
}
