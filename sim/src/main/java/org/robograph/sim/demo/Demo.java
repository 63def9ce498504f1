package org.robograph.sim.demo;

import java.io.IOException;
import java.io.InputStream;
import java.io.PrintStream;
import java.net.BindException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.robograph.agent.app.Agent;
import org.robograph.agent.app.CanNodes;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.agent.nav.RobotPose;
import org.robograph.dispatch.NetSource;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.web.WebConfig;
import org.robograph.jipc.web.WebGateway;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetWriter;
import org.robograph.sim.fleet.FleetDispatcher;
import org.robograph.sim.fleet.FleetNets;
import org.robograph.sim.fleet.IntrusionDetector;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.run.Simulation;
import org.robograph.sim.run.SimulatorSupportProvider;
import org.robograph.sim.run.WorldMaps;
import org.robograph.sim.world.SimClock;
import org.robograph.sim.world.StartableWall;

/**
 * One run of the demo: the broker on loopback with a generated ACL, the web gateway, one simulation with N
 * robots, one agent per robot, the intrusion detector, the monitor and {@code fleet/dispatch} running the
 * scenario's fleet net; every component a separate JIPC client over a real socket. {@link #run} prints the
 * live status and returns the summary when the simulated {@code duration} is over or {@code stop} is counted down.
 */
public final class Demo {

    /** What to run. {@code duration}: simulated seconds (empty: until stopped). {@code httpPort} 0: any free port. */
    public record Options(int robots, String scenario, double speed, Optional<Double> duration, boolean headless,
                          int brokerPort, int httpPort, double statusEverySeconds, Map<String, Double> kills,
                          double lostAfter, boolean processes, Map<String, Double> revives) {
        public Options {
            kills = Map.copyOf(kills);
            revives = Map.copyOf(revives);
            for (var r : revives.entrySet()) {
                if (!kills.containsKey(r.getKey()) || kills.get(r.getKey()) >= r.getValue()) {
                    throw new IllegalArgumentException("--revive " + r.getKey() + "@" + r.getValue()
                            + ": the robot's agent must be killed (--kill) before it is revived");
                }
            }
        }
    }

    private final Options options;
    private final PrintStream out;

    public Demo(Options options, PrintStream out) {
        this.options = options;
        this.out = out;
    }

    /** Runs until the duration is over or {@code stop} reaches zero; the summary has {@code clean} = true when nothing failed. */
    public Map<String, Object> run(CountDownLatch stop) throws Exception {
        if (options.processes()) {
            return new DemoProcesses(options, out).run(stop);
        }
        long wallStart = System.nanoTime();
        Scenario scenario = scenario(options.scenario(), options.robots(), options.lostAfter());
        DemoAcl acl = DemoAcl.generate(scenario.robots());
        Path dir = Files.createTempDirectory("robograph-demo");
        PetriNet fleetNet = scenario.fleetNet();
        Path netsDir = writeNets(dir, fleetNet);
        NetSource nets = NetSource.of(fleetNet).orElse(FleetNets.withLibrary());
        List<AutoCloseable> open = new ArrayList<>();
        Map<String, Object> summary;
        try {
            BrokerServer broker = BrokerServer.start(BrokerConfig.builder().port(options.brokerPort()).bind("127.0.0.1")
                    .acl(acl.policy()).build());
            open.add(broker);
            String host = "127.0.0.1";
            int port = broker.port();
            out.println("broker     jipc://" + host + ":" + port + "  (ACL generated; robots " + String.join(", ", scenario.robots()) + ")");
            Optional<WebGateway> web = startWeb(broker, dir, netsDir, scenario.world().name());
            web.ifPresent(open::add);
            out.println("operator   name ops/<anything>  token " + acl.operatorToken());
            out.println("viewer     name web/<anything>  token " + acl.viewerToken());
            web.ifPresentOrElse(w -> out.println("web        http://" + host + ":" + w.port() + "/  (log in with a name and token above)"),
                    () -> out.println("web        the web monitor is not available"));
            if (!options.headless() && hasDisplay()) {
                out.println("ide        the IDE's monitor mode is not available yet; use the web monitor");
            }
            StartableWall wall = new StartableWall();
            Simulation sim = new Simulation(scenario.world(), SimClock.paced(Simulation.epoch(), options.speed(), wall));
            open.add(0, sim);
            for (String r : scenario.robots()) {
                sim.addRobot(r, scenario.starts().get(r));
            }
            Optional<String> robotToken = Optional.of(acl.robotToken());
            sim.connect(host, port, robotToken);
            Map<String, Agent> agents = new LinkedHashMap<>();
            for (String r : scenario.robots()) {
                Pose p = scenario.starts().get(r);
                Agent agent = startAgent(sim, scenario, r, p, host, port, robotToken, nets);
                open.add(0, agent);
                agents.put(r, agent);
            }
            for (String r : options.kills().keySet()) {
                if (!agents.containsKey(r)) {
                    throw new IllegalArgumentException("--kill " + r + ": no such robot (" + String.join(", ", agents.keySet()) + ")");
                }
            }
            Map<String, Double> kills = new LinkedHashMap<>(options.kills());
            Map<String, Double> revives = new LinkedHashMap<>(options.revives());
            Optional<String> fleetToken = Optional.of(acl.fleetToken());
            FleetMonitor monitor = FleetMonitor.start(host, port, fleetToken, scenario, sim::time);
            open.add(0, monitor);
            open.add(0, IntrusionDetector.start(host, port, fleetToken, "fleet/detector"));
            FleetDispatcher fleet = FleetDispatcher.start(host, port, fleetToken, sim.robotTime(), nets);
            open.add(0, fleet);
            out.println("fleet      " + FleetDispatcher.NAME + " (scope *) runs " + fleetNet.name() + " for "
                    + scenario.robots().size() + " robots; speed " + options.speed() + "x"
                    + options.duration().map(d -> ", " + d + " simulated seconds").orElse(", until Ctrl-C"));
            wall.start();
            sim.start();
            // a cold JVM at many times real time: no patrol before every robot knows where it is
            for (var a : agents.entrySet()) {
                try {
                    a.getValue().located().toCompletableFuture().get(30, TimeUnit.SECONDS);
                } catch (TimeoutException e) {
                    throw new IllegalStateException(a.getKey() + " published no robot_pose within 30 s of wall time");
                }
            }
            fleet.run("demo", fleetNet.name(), scenario.name(), scenario.fleetArgs());
            long simStartWall = System.nanoTime();
            long nextStatus = System.nanoTime();
            while (true) {
                if (sim.failure().isPresent()) {
                    throw new IllegalStateException("the simulation stopped", sim.failure().get());
                }
                if (options.duration().isPresent() && sim.time() >= options.duration().get()) {
                    break;
                }
                for (var k : List.copyOf(kills.entrySet())) {
                    if (sim.time() >= k.getValue()) {
                        kills.remove(k.getKey());
                        out.printf(Locale.ROOT, "--- t=%6.1f s: killing the agent of %s (its modules and dispatcher disconnect)%n",
                                sim.time(), k.getKey());
                        monitor.killed(k.getKey(), sim.time());
                        agents.get(k.getKey()).close();
                    }
                }
                for (var k : List.copyOf(revives.entrySet())) {
                    if (sim.time() >= k.getValue() && !kills.containsKey(k.getKey())) {
                        revives.remove(k.getKey());
                        String r = k.getKey();
                        Pose at = sim.call(s -> s.robot(r).body().pose()).get(10, TimeUnit.SECONDS);
                        out.printf(Locale.ROOT, "--- t=%6.1f s: starting the agent of %s again%n", sim.time(), r);
                        monitor.revived(r, sim.time());
                        Agent agent = startAgent(sim, scenario, r, at, host, port, robotToken, nets);
                        open.add(0, agent);
                        agents.put(r, agent);
                    }
                }
                if (scenario.endsWithFleetTask() && monitor.fleetTaskEnded()) {
                    out.println("the fleet task " + fleetNet.name() + " has ended");
                    break;
                }
                if (System.nanoTime() >= nextStatus) {
                    printStatus(sim.time(), monitor);
                    nextStatus += (long) (options.statusEverySeconds() * 1e9);
                }
                if (stop.await(50, TimeUnit.MILLISECONDS)) {
                    out.println("stopping (interrupted)");
                    break;
                }
            }
            printStatus(sim.time(), monitor);
            double wallSeconds = (System.nanoTime() - simStartWall) / 1e9;
            summary = new LinkedHashMap<>();
            summary.put("scenario", options.scenario());
            summary.put("world", scenario.world().name());
            summary.put("fleetTaskEnded", monitor.fleetTaskEnded());
            summary.put("simulatedSeconds", Math.round(sim.time() * 100) / 100.0);
            summary.put("wallSeconds", Math.round(wallSeconds * 100) / 100.0);
            summary.put("speedRequested", options.speed());
            summary.put("speedAchieved", Math.round(sim.time() / wallSeconds * 100) / 100.0);
            summary.put("startupSeconds", Math.round((simStartWall - wallStart) / 1e7) / 100.0);
            summary.putAll(monitor.summary());
            summary.put("clean", sim.failure().isEmpty() && ((List<?>) summary.get("errors")).isEmpty());
        } finally {
            for (AutoCloseable c : open) {
                try {
                    c.close();
                } catch (Exception e) {
                    out.println("while stopping: " + e);
                }
            }
            DemoProcesses.deleteTree(dir);
        }
        printSummary(summary);
        return summary;
    }

    private static Agent startAgent(Simulation sim, Scenario scenario, String r, Pose p, String host, int port,
                                    Optional<String> token, NetSource nets) throws Exception {
        ModuleContext ctx = new ModuleContext(r, host, port, token, sim.robotTime());
        return Agent.start(new Agent.Config(ctx, CanNodes.loopback(sim.robot(r).network()), WorldMaps.of(scenario.world()),
                new RobotPose(p.x(), p.y(), p.heading()), RobotGeometry.STANDARD, true, nets));
    }

    /** The scenario named {@code name} (surveillance | tour) for {@code robots} robots. */
    public static Scenario scenario(String name, int robots, double lostAfter) throws Exception {
        return switch (name) {
            case "surveillance" -> SurveillanceScenario.of(SimulatorSupportProvider.world("office"), robots, lostAfter);
            case "tour" -> TourScenario.of(SimulatorSupportProvider.world("exhibition"), robots);
            default -> throw new IllegalArgumentException("unknown scenario '" + name + "' (surveillance | tour)");
        };
    }

    /** Copies the built-in world {@code worldName} into {@code dir} for the web monitor; empty when there is none. */
    static Optional<Path> worldFile(Path dir, String worldName) throws IOException {
        Path world = dir.resolve(worldName + ".yaml");
        try (InputStream in = Demo.class.getClassLoader().getResourceAsStream("worlds/" + worldName + ".yaml")) {
            if (in == null) {
                return Optional.empty();
            }
            Files.copy(in, world, StandardCopyOption.REPLACE_EXISTING);
        }
        return Optional.of(world);
    }

    private Optional<WebGateway> startWeb(BrokerServer broker, Path dir, Path netsDir, String worldName)
            throws IOException, InterruptedException {
        Path world = dir.resolve(worldName + ".yaml");
        try (InputStream in = Demo.class.getClassLoader().getResourceAsStream("worlds/" + worldName + ".yaml")) {
            if (in != null) {
                Files.copy(in, world, StandardCopyOption.REPLACE_EXISTING);
            }
        }
        WebConfig config = WebConfig.of(options.httpPort()).withNets(netsDir);
        if (Files.exists(world)) {
            config = config.withWorld(world);
        }
        try {
            return Optional.of(WebGateway.start(broker, config));
        } catch (Exception e) {
            if (e instanceof BindException || e.getCause() instanceof BindException) {
                out.println("web        port " + options.httpPort() + " is busy; using a free port");
                return Optional.of(WebGateway.start(broker, WebConfig.of(0).withNets(netsDir)
                        .withWorld(world)));
            }
            throw e;
        }
    }

    static Path writeNets(Path dir, PetriNet fleetNet) throws IOException {
        Path nets = Files.createDirectories(dir.resolve("nets"));
        NetLibrary library = NetLibrary.builtIn();
        for (String name : library.names()) {
            Files.writeString(nets.resolve(name + ".net.xml"), library.xml(name).orElseThrow());
        }
        Files.writeString(nets.resolve(fleetNet.name() + ".net.xml"), NetWriter.write(fleetNet));
        return nets;
    }

    static boolean hasDisplay() {
        String d = System.getenv("DISPLAY");
        String w = System.getenv("WAYLAND_DISPLAY");
        return (d != null && !d.isBlank()) || (w != null && !w.isBlank());
    }

    void printStatus(double t, FleetMonitor monitor) {
        StringBuilder b = new StringBuilder(String.format(Locale.ROOT, "--- t=%6.1f s%n", t));
        for (String line : monitor.statusLines()) {
            b.append("  ").append(line).append(System.lineSeparator());
        }
        out.print(b);
        out.flush();
    }

    @SuppressWarnings("unchecked")
    void printSummary(Map<String, Object> s) {
        out.println("=== summary: " + s.get("simulatedSeconds") + " simulated s in " + s.get("wallSeconds") + " wall s ("
                + s.get("speedAchieved") + "x of " + s.get("speedRequested") + "x requested)");
        for (Map<String, Object> r : (List<Map<String, Object>>) s.get("robots")) {
            out.println("  " + r.get("robot") + ": " + r.get("pointsVisited") + " points visited " + r.get("visited")
                    + " on route " + r.get("route") + ", battery " + r.get("battery"));
        }
        List<Map<String, Object>> alarms = (List<Map<String, Object>>) s.get("alarms");
        out.println("  alarms: " + alarms.size());
        for (Map<String, Object> a : alarms) {
            String queued = Boolean.TRUE.equals(a.get("queued"))
                    ? (a.get("abandonedBy") != null ? " (" + a.get("abandonedBy") + " was lost on the way: queued again)"
                    : " (no robot idle: queued)") + (a.get("assigned") != null ? " until t=" + a.get("assignedAt") : " and still waiting")
                    : "";
            String dropped = Boolean.TRUE.equals(a.get("dropped")) ? " DROPPED (queue full)" : "";
            out.println("    at t=" + a.get("at") + " (" + a.get("x") + ", " + a.get("y") + ") seen by " + a.get("seenBy")
                    + dropped + queued + ": sent " + a.get("assigned") + " (nearest idle: " + a.get("nearestIdle") + "), arrived t="
                    + a.get("arrivedAt") + ", done t=" + a.get("doneAt") + ", response " + a.get("responseSeconds") + " s");
        }
        List<Map<String, Object>> pre = (List<Map<String, Object>>) s.get("preemptions");
        out.println("  preemptions: " + pre.size());
        for (Map<String, Object> p : pre) {
            out.println("    " + p.get("robot") + " " + p.get("task") + " suspended t=" + p.get("suspendedAt") + " by "
                    + p.get("by") + ", resumed t=" + p.get("resumedAt")
                    + (p.get("endedSuspendedAt") != null ? " (cancelled while suspended t=" + p.get("endedSuspendedAt") + ")" : ""));
        }
        for (Map<String, Object> l : (List<Map<String, Object>>) s.get("lost")) {
            out.println("  lost: " + l.get("robot") + " killed t=" + l.get("killedAt") + ", noticed t=" + l.get("noticedAt")
                    + ", route taken over by " + l.get("takenOverBy") + " (nearest remaining: " + l.get("nearestRemaining")
                    + ") at t=" + l.get("takenOverAt") + ", its patrol started t=" + l.get("takeoverStartedAt")
                    + (l.get("revivedAt") != null ? ", agent started again t=" + l.get("revivedAt") : "")
                    + (l.get("backAt") != null ? ", heard again t=" + l.get("backAt") + (l.get("routeGivenBackBy") != null
                    ? ", route given back by " + l.get("routeGivenBackBy") : "") + ", patrolling its own route again t="
                    + l.get("reinstatedAt") : ""));
        }
        for (Object e : (List<?>) s.get("errors")) {
            out.println("  error: " + e);
        }
        out.flush();
    }
}
