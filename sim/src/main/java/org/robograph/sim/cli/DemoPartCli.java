package org.robograph.sim.cli;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.net.InetAddress;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.robograph.agent.app.Agent;
import org.robograph.agent.app.CanNodes;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.can.CanBusSpec;
import org.robograph.agent.can.socketcand.SocketcandServer;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.agent.nav.RobotPose;
import org.robograph.dispatch.NetSource;
import org.robograph.jipc.broker.cli.BrokerCli;
import org.robograph.sim.demo.Demo;
import org.robograph.sim.demo.Scenario;
import org.robograph.sim.demo.SharedTime;
import org.robograph.sim.demo.SurveillanceScenario;
import org.robograph.sim.fleet.FleetDispatcher;
import org.robograph.sim.fleet.FleetNets;
import org.robograph.sim.fleet.IntrusionDetector;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.run.Simulation;
import org.robograph.sim.run.WorldMaps;
import org.robograph.sim.world.SimClock;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * The parts of {@code demo --processes}, each a process that {@code DemoProcesses} starts with this class
 * path: {@code broker} (the stock {@link BrokerCli} with its web gateway), {@code sim} (the scenario's robots
 * in one simulation, each robot's CAN bus served over socketcand), {@code agent} (one robot's agent on that
 * bus, with the fleet's robot nets) and {@code fleet} ({@code fleet/dispatch} and the intrusion detector).
 * Tokens come in an {@code @FILE} argument file (picocli's), never on the command line.
 *
 * <p>The parent talks to a part over its standard streams: a part prints {@code ready} (the simulator first
 * one {@code can ROBOT PORT} line per robot, then waits for {@code connect}: the broker is up) once connected;
 * it reads {@code start MILLIS} (simulated zero on
 * the wall clock, {@link SharedTime}) and, for the fleet, {@code run} (start the scenario's fleet task); at the
 * end of its standard input (the parent ended, even killed) it exits.
 */
@Command(name = "demo-part", mixinStandardHelpOptions = true,
        description = "One part of ./robograph demo --processes (started by the demo, not by hand).",
        subcommands = {DemoPartCli.Sim.class, DemoPartCli.AgentPart.class, DemoPartCli.Fleet.class})
public final class DemoPartCli {

    /** What every part but the broker needs to rebuild the scenario and reach the broker. */
    static final class Common {
        @Option(names = "--scenario", defaultValue = "surveillance")
        String scenario;

        @Option(names = "--robots", defaultValue = "3")
        int robots;

        @Option(names = "--lost-after", defaultValue = "" + SurveillanceScenario.LOST_AFTER)
        double lostAfter;

        @Option(names = "--speed", defaultValue = "1")
        double speed;

        @Option(names = "--broker", required = true, paramLabel = "HOST:PORT")
        String broker;

        @Option(names = "--token", paramLabel = "T", description = "token (give it in an @FILE)")
        String token;

        Scenario scenario() throws Exception {
            return Demo.scenario(scenario, robots, lostAfter);
        }

        String host() {
            return broker.substring(0, broker.lastIndexOf(':'));
        }

        int port() {
            return Integer.parseInt(broker.substring(broker.lastIndexOf(':') + 1));
        }

        Optional<String> token() {
            return Optional.ofNullable(token);
        }
    }

    /** Reads the parent's commands; the end of standard input ends this process. */
    static final class Parent {
        private final SharedTime time;
        private final Runnable onRun;
        private final CountDownLatch gone = new CountDownLatch(1);
        private final CountDownLatch connect = new CountDownLatch(1);

        Parent(SharedTime time, Runnable onRun) {
            this.time = time;
            this.onRun = onRun;
        }

        /** Waits for {@code connect} (the broker is up); false when the parent went away first. */
        boolean awaitConnect() throws InterruptedException {
            while (!connect.await(100, java.util.concurrent.TimeUnit.MILLISECONDS)) {
                if (gone.getCount() == 0) {
                    return false;
                }
            }
            return true;
        }

        /** Waits for the end of the parent's input. */
        void await() throws InterruptedException {
            gone.await();
        }

        void follow() throws InterruptedException {
            listen();
            gone.await();
        }

        void listen() {
            Thread t = new Thread(() -> {
                try (BufferedReader in = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8))) {
                    for (String line; (line = in.readLine()) != null; ) {
                        if (line.startsWith("start ")) {
                            time.start(Long.parseLong(line.substring("start ".length()).trim()));
                        } else if (line.equals("run")) {
                            onRun.run();
                        } else if (line.equals("connect")) {
                            connect.countDown();
                        }
                    }
                } catch (Exception e) {
                    System.err.println("demo part: reading the parent's commands: " + e);
                }
                gone.countDown();
            }, "demo-parent");
            t.setDaemon(true);
            t.start();
        }
    }

    private static void ready(PrintStream out) {
        out.println("ready");
        out.flush();
    }

    @Command(name = "sim", description = "The scenario's robots in one simulation; each robot's CAN bus over socketcand.")
    static final class Sim implements Callable<Integer> {
        @Mixin
        Common common;

        @Override
        public Integer call() throws Exception {
            Scenario s = common.scenario();
            SharedTime time = new SharedTime(common.speed, Simulation.epoch());
            try (Simulation sim = new Simulation(s.world(), SimClock.paced(Simulation.epoch(), common.speed, time.wall()))) {
                java.util.List<SocketcandServer> servers = new java.util.ArrayList<>();
                try {
                    for (String r : s.robots()) {
                        Simulation.SimulatedRobot robot = sim.addRobot(r, s.starts().get(r));
                        SocketcandServer server = SocketcandServer.start(robot.network(), "can0", InetAddress.getLoopbackAddress(), 0);
                        servers.add(server);
                        System.out.println("can " + r + " " + server.port());
                    }
                    System.out.flush();
                    // the CAN buses are served before the broker is up, so that the agents can start with it
                    Parent parent = new Parent(time, () -> { });
                    parent.listen();
                    if (!parent.awaitConnect()) {
                        return 0;
                    }
                    sim.connect(common.host(), common.port(), common.token());
                    sim.start();
                    ready(System.out);
                    parent.await();
                    return sim.failure().isPresent() ? 1 : 0;
                } finally {
                    servers.forEach(SocketcandServer::close);
                    time.close();
                }
            }
        }
    }

    @Command(name = "agent", description = "One robot's agent on a CAN bus served by the demo's simulator.")
    static final class AgentPart implements Callable<Integer> {
        @Mixin
        Common common;

        @Option(names = "--robot", required = true)
        String robot;

        @Option(names = "--can", required = true, paramLabel = "SPEC", description = "socketcand:HOST:PORT")
        String can;

        @Option(names = "--at", paramLabel = "X,Y,RADIANS", description = "start pose (default: the scenario's)")
        String at;

        @Override
        public Integer call() throws Exception {
            Scenario s = common.scenario();
            Pose p = s.starts().get(robot);
            if (at != null) {
                String[] v = at.split(",");
                p = new Pose(Double.parseDouble(v[0]), Double.parseDouble(v[1]), Double.parseDouble(v[2]));
            }
            if (p == null) {
                System.err.println("agent: no robot " + robot + " in the scenario " + s.name() + " " + s.robots());
                return 2;
            }
            SharedTime time = new SharedTime(common.speed, Simulation.epoch());
            ModuleContext ctx = new ModuleContext(robot, common.host(), common.port(), common.token(), time);
            try (Agent agent = Agent.start(new Agent.Config(ctx, CanNodes.of(CanBusSpec.parse(can)), WorldMaps.of(s.world()),
                    new RobotPose(p.x(), p.y(), p.heading()), RobotGeometry.STANDARD, true, FleetNets.withLibrary()))) {
                ready(System.out);
                new Parent(time, () -> { }).follow();
                return 0;
            } finally {
                time.close();
            }
        }
    }

    @Command(name = "fleet", description = "fleet/dispatch (scope *) and the intrusion detector.")
    static final class Fleet implements Callable<Integer> {
        @Mixin
        Common common;

        @Override
        public Integer call() throws Exception {
            Scenario s = common.scenario();
            SharedTime time = new SharedTime(common.speed, Simulation.epoch());
            NetSource nets = NetSource.of(s.fleetNet()).orElse(FleetNets.withLibrary());
            try (IntrusionDetector detector = IntrusionDetector.start(common.host(), common.port(), common.token(), "fleet/detector");
                 FleetDispatcher fleet = FleetDispatcher.start(common.host(), common.port(), common.token(), time, nets)) {
                ready(System.out);
                new Parent(time, () -> fleet.run("demo", s.fleetNet().name(), s.name(), s.fleetArgs())).follow();
                return 0;
            } finally {
                time.close();
            }
        }
    }

    /** Runs a part; {@code broker ARGS} runs {@link BrokerCli} with ARGS and ends with the parent too. */
    public static void main(String[] args) {
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("logback.configurationFile", "jipc-broker-logback.xml");
        }
        if (System.getProperty("jipc.log.level") == null) {
            System.setProperty("jipc.log.level", "WARN");
        }
        // Ctrl-C reaches the whole process group: the demo stops its parts itself, after its summary
        sun.misc.Signal.handle(new sun.misc.Signal("INT"), sun.misc.SignalHandler.SIG_IGN);
        if (args.length > 0 && args[0].equals("broker")) {
            Thread parent = new Thread(() -> {
                try {
                    while (System.in.read() >= 0) {
                        // the broker takes no commands; only the end of the input matters
                    }
                } catch (Exception e) {
                    // a closed input is the same as its end
                }
                System.exit(0);
            }, "demo-parent");
            parent.setDaemon(true);
            parent.start();
            System.exit(new CommandLine(new BrokerCli()).execute(Arrays.copyOfRange(args, 1, args.length)));
        }
        System.exit(new CommandLine(new DemoPartCli()).execute(args));
    }
}
