package org.robograph.systest.robot;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.client.Publication;
import org.robograph.nets.library.NetLibrary;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.run.SimulatedSystem;
import org.robograph.sim.world.World;
import org.robograph.sim.world.WorldReader;

/**
 * A broker on an ephemeral loopback port, the office world with robot r1 and its agent (every module a
 * JIPC client over a real socket), and a test client {@code test/harness} that sends requests to
 * {@code r1/dispatch} and records what comes back.
 */
final class RobotHarness implements AutoCloseable {
    static final String ROBOT = "r1";
    /** Simulated seconds per wall second: fast, yet leaving the control loop through the broker time to react. */
    static final double SPEED = 8;
    static final List<String> RECORDED = List.of("End_Petri_Net", "Petri_Net_Accepted", "Petri_Net_Rejected", "set_goal",
            "navigator_plan", "follow_path", "autonomous_stopped", "stop_robot", "say_text", "speech", "say_done",
            "face_people", "head_command", "face_done", "hardware_fault", "hardware_recovered", "battery", "bumpers",
            "motor_status");

    final BrokerServer broker;
    final SimulatedSystem system;
    final JipcClient client;
    final List<Message> received = new CopyOnWriteArrayList<>();
    /** Simulated time (s) at which each recorded message arrived, by broker sequence number. */
    final Map<Long, Double> arrivedAt = new ConcurrentHashMap<>();
    private final Map<String, CompletableFuture<Map<String, Object>>> ends = new ConcurrentHashMap<>();

    private RobotHarness(BrokerServer broker, SimulatedSystem system, JipcClient client) {
        this.broker = broker;
        this.system = system;
        this.client = client;
    }

    static RobotHarness start(Pose at) throws Exception {
        BrokerServer broker = BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build());
        SimulatedSystem system = null;
        JipcClient client = null;
        try {
            World world = new WorldReader().readResource("worlds/office.yaml");
            system = SimulatedSystem.start(world, ROBOT, at, SPEED, false, new LibraryNetSource(NetLibrary.builtIn()),
                    "127.0.0.1", broker.port(), Optional.empty());
            client = JipcClient.builder().address("127.0.0.1", broker.port()).name("test/harness").build();
            client.connect().get(10, TimeUnit.SECONDS);
            RobotHarness h = new RobotHarness(broker, system, client);
            // only the low-rate types: a test client that parsed every pose and sonar message would fall behind
            for (String type : RECORDED) {
                client.subscribe(type, ROBOT + "/*", h::onMessage);
            }
            client.catalog().get(10, TimeUnit.SECONDS);
            system.agent().located().toCompletableFuture().get(30, TimeUnit.SECONDS);
            return h;
        } catch (Exception | Error e) {
            if (client != null) {
                client.close();
            }
            if (system != null) {
                system.close();
            }
            broker.close();
            throw e;
        }
    }

    private void onMessage(Message m) {
        arrivedAt.put(m.seq(), system.simulation().clock().elapsed().toNanos() / 1e9);
        received.add(m);
        if (m.type().equals("End_Petri_Net") && m.data().get("id") instanceof String id) {
            ends.computeIfAbsent(id, k -> new CompletableFuture<>()).complete(m.data());
        }
    }

    /** Asks r1's dispatcher to run {@code net} as task {@code id}; the future completes with its End_Petri_Net. */
    CompletableFuture<Map<String, Object>> run(String net, String id, Map<String, Object> args) {
        return run(net, id, args, Map.of());
    }

    /** As {@link #run(String, String, Map)}, with more request fields ({@code priority}, {@code mode}, ...). */
    CompletableFuture<Map<String, Object>> run(String net, String id, Map<String, Object> args, Map<String, Object> more) {
        CompletableFuture<Map<String, Object>> end = ends.computeIfAbsent(id, k -> new CompletableFuture<>());
        Map<String, Object> req = new LinkedHashMap<>(more);
        req.put("net", net);
        req.put("id", id);
        req.put("args", args);
        client.publish(Publication.to(ROBOT + "/dispatch", "Run_Petri_Net", req));
        return end;
    }

    /** The robot's true pose, read between two simulation steps. */
    Pose truePose() throws Exception {
        return system.simulation().call(s -> s.robot(ROBOT).body().pose()).get(5, TimeUnit.SECONDS);
    }

    /** Simulated seconds since the start, read between two steps. */
    double simTime() throws Exception {
        return system.simulation().call(s -> s.time()).get(5, TimeUnit.SECONDS);
    }

    /** Waits until the simulation has run {@code seconds}, up to {@code wallSeconds}. */
    void awaitSimTime(double seconds, double wallSeconds) throws Exception {
        long deadline = System.nanoTime() + (long) (wallSeconds * 1e9);
        while (simTime() < seconds) {
            if (System.nanoTime() > deadline) {
                throw new AssertionError("simulation did not reach " + seconds + " s within " + wallSeconds + " s");
            }
            synchronized (this) {
                wait(20);
            }
        }
    }

    /** The first recorded message of {@code type} whose data matches, waiting up to {@code wallSeconds}. */
    Message await(String type, java.util.function.Predicate<Map<String, Object>> matching, double wallSeconds)
            throws InterruptedException {
        long deadline = System.nanoTime() + (long) (wallSeconds * 1e9);
        while (true) {
            for (Message m : received) {
                if (m.type().equals(type) && matching.test(m.data())) {
                    return m;
                }
            }
            if (System.nanoTime() > deadline) {
                throw new AssertionError("no " + type + " within " + wallSeconds + " s; got " + received);
            }
            synchronized (this) {
                wait(20);
            }
        }
    }

    List<Message> messages(String type) {
        return received.stream().filter(m -> m.type().equals(type)).toList();
    }

    @Override
    public void close() {
        client.close();
        system.close();
        broker.close();
    }
}
