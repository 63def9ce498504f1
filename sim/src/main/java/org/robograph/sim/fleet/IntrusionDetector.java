package org.robograph.sim.fleet;

import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import org.robograph.jipc.client.JipcClient;

/**
 * Turns the robots' person detectors into {@code intrusion_alarm{x, y, robot, intruder}}: a client of its
 * own that follows every robot's {@code people} and {@code ground_truth} (from {@code rN/sim}) and, the first
 * time a robot sees someone of kind {@code intruder}, publishes where on the map (robot pose + bearing and
 * distance). One alarm per intruder per run. (The agent's modules do not publish detections themselves.)
 */
public final class IntrusionDetector implements AutoCloseable {
    public static final String ALARM = "intrusion_alarm";

    private final JipcClient client;
    private final Map<String, double[]> poses = new ConcurrentHashMap<>();
    private final Set<String> alarmed = new HashSet<>();

    private IntrusionDetector(JipcClient client) {
        this.client = client;
    }

    public static IntrusionDetector start(String host, int port, Optional<String> token, String name) throws Exception {
        JipcClient c = JipcClient.builder().address(host, port).name(name).token(token.orElse(null)).build();
        try {
            c.connect().get(15, TimeUnit.SECONDS);
            c.define(ALARM, Map.of("fields", Map.of("x", "number", "y", "number", "robot", "string", "intruder", "string"),
                    "required", List.of("x", "y")), false, "An intruder seen at (x, y) on the map (m) by a robot's person detector.");
            IntrusionDetector d = new IntrusionDetector(c);
            c.subscribe("ground_truth", "*/sim", m -> d.pose(m.from(), m.data()));
            c.subscribe("people", "*/sim", m -> d.people(m.from(), m.data()));
            c.catalog().get(15, TimeUnit.SECONDS);
            return d;
        } catch (Exception | Error e) {
            c.close();
            throw e;
        }
    }

    private void pose(String from, Map<String, Object> d) {
        poses.put(from, new double[] {num(d.get("x")), num(d.get("y")), num(d.get("theta"))});
    }

    private void people(String from, Map<String, Object> d) {
        double[] p = poses.get(from);
        if (p == null || !(d.get("people") instanceof List<?> seen)) {
            return;
        }
        for (Object o : seen) {
            if (!(o instanceof Map<?, ?> person) || !"intruder".equals(person.get("kind"))) {
                continue;
            }
            String who = String.valueOf(person.get("name"));
            synchronized (alarmed) {
                if (!alarmed.add(who)) {
                    continue;
                }
            }
            double a = p[2] + num(person.get("bearing"));
            double r = num(person.get("distance"));
            String robot = from.substring(0, from.indexOf('/'));
            client.publish(ALARM, Map.of("x", round(p[0] + r * Math.cos(a)), "y", round(p[1] + r * Math.sin(a)),
                    "robot", robot, "intruder", who));
        }
    }

    private static double round(double v) {
        return Math.round(v * 100) / 100.0;
    }

    private static double num(Object o) {
        return ((Number) o).doubleValue();
    }

    @Override
    public void close() {
        client.close();
    }
}
