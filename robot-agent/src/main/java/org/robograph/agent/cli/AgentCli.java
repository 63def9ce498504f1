package org.robograph.agent.cli;

import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.robograph.agent.app.Agent;
import org.robograph.agent.app.CanNodes;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotTime;
import org.robograph.agent.app.SimulatorSupport;
import org.robograph.agent.can.CanBusSpec;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.agent.nav.RobotMap;
import org.robograph.agent.nav.RobotPose;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.nets.library.NetLibrary;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code ./robograph agent --robot r1 --broker HOST:PORT [--token T] [--can SPEC] [--sim WORLD]}: one
 * robot's agent process (hardware servers, control modules and the robot's dispatcher, each a JIPC
 * client {@code r1/...}). With {@code --sim} the robot's devices are simulated in this process on a
 * loopback bus (needs the simulator on the class path); otherwise the agent talks to real or remote CAN
 * and needs {@code --map}.
 */
@Command(name = "agent", mixinStandardHelpOptions = true, description = "Run one robot's agent process.")
public final class AgentCli implements Callable<Integer> {

    @Option(names = "--robot", required = true, paramLabel = "NAME", description = "robot name (client names NAME/...)")
    String robot;

    @Option(names = "--broker", required = true, paramLabel = "HOST:PORT", description = "the JIPC broker")
    String broker;

    @Option(names = "--token", paramLabel = "T", description = "token for the broker's ACL")
    String token;

    @Option(names = "--can", paramLabel = "SPEC", defaultValue = "loopback",
            description = "loopback | socketcan:IFACE | socketcand:HOST:PORT[/BUS] (default: ${DEFAULT-VALUE})")
    String can;

    @Option(names = "--sim", paramLabel = "WORLD", description = "simulate the robot in this process: a world YAML file or office | exhibition")
    String sim;

    @Option(names = "--map", paramLabel = "WORLD", description = "the navigation map (a world YAML file or office | exhibition); default: the --sim world")
    String map;

    @Option(names = "--robot-at", paramLabel = "X,Y[,DEG]", description = "start pose on the map (default with --sim: the dock)")
    String robotAt;

    @Option(names = "--speed", paramLabel = "N", defaultValue = "1", description = "with --sim: simulated seconds per wall second")
    double speed;

    @Option(names = "--ground-truth", description = "correct localisation from the simulator's ground truth")
    boolean groundTruth;

    private final CountDownLatch stop = new CountDownLatch(1);

    /** A started agent and, with {@code --sim}, its simulated robot. */
    public record Running(Agent agent, Optional<SimulatorSupport.Simulated> simulated) implements AutoCloseable {
        @Override
        public void close() {
            agent.close();
            simulated.ifPresent(SimulatorSupport.Simulated::close);
        }
    }

    /** Starts what the options describe; a usage error throws {@link CommandLine.ParameterException}-like {@link IllegalArgumentException}. */
    public Running start() throws Exception {
        int colon = broker.lastIndexOf(':');
        if (colon <= 0) {
            throw new IllegalArgumentException("--broker expects HOST:PORT, got '" + broker + "'");
        }
        String host = broker.substring(0, colon);
        int port;
        try {
            port = Integer.parseInt(broker.substring(colon + 1));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--broker port is not a number: '" + broker + "'");
        }
        Optional<String> tok = Optional.ofNullable(token);
        Optional<RobotPose> at = Optional.ofNullable(robotAt).map(AgentCli::pose);
        CanBusSpec spec = CanBusSpec.parse(can);
        Optional<SimulatorSupport> support = SimulatorSupport.find();
        if (sim != null) {
            if (!(spec instanceof CanBusSpec.Loopback)) {
                throw new IllegalArgumentException("--sim puts the simulated devices on an in-process loopback bus; drop --can "
                        + can + " (or run the simulator separately and connect with --can socketcand:HOST:PORT)");
            }
            SimulatorSupport s = support.orElseThrow(() -> new IllegalArgumentException(
                    "--sim needs the simulator (robograph-sim) on the class path; use ./robograph run NET --sim, "
                            + "or start org.robograph.agent.cli.AgentCli with the sim module's class path"));
            SimulatorSupport.Simulated simulated = s.start(sim, robot, at, speed, host, port, tok);
            try {
                ModuleContext ctx = new ModuleContext(robot, host, port, tok, simulated.time());
                Agent agent = Agent.start(new Agent.Config(ctx, simulated.can(), map == null ? simulated.map() : s.loadMap(map),
                        simulated.start(), RobotGeometry.STANDARD, groundTruth, new LibraryNetSource(NetLibrary.builtIn())));
                simulated.run();
                return new Running(agent, Optional.of(simulated));
            } catch (Exception | Error e) {
                simulated.close();
                throw e;
            }
        }
        if (map == null) {
            throw new IllegalArgumentException("the navigator needs a map: give --map WORLD (or --sim WORLD)");
        }
        RobotMap m = support.orElseThrow(() -> new IllegalArgumentException(
                "--map reads world files with the simulator's reader (robograph-sim), which is not on the class path")).loadMap(map);
        ModuleContext ctx = new ModuleContext(robot, host, port, tok, RobotTime.system());
        Agent agent = Agent.start(new Agent.Config(ctx, CanNodes.of(spec), m, at.orElse(new RobotPose(0, 0, 0)),
                RobotGeometry.STANDARD, groundTruth, new LibraryNetSource(NetLibrary.builtIn())));
        return new Running(agent, Optional.empty());
    }

    static RobotPose pose(String text) {
        String[] p = text.split(",");
        if (p.length < 2 || p.length > 3) {
            throw new IllegalArgumentException("--robot-at expects X,Y or X,Y,DEGREES, got '" + text + "'");
        }
        try {
            return new RobotPose(Double.parseDouble(p[0].trim()), Double.parseDouble(p[1].trim()),
                    p.length == 3 ? Math.toRadians(Double.parseDouble(p[2].trim())) : 0);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("--robot-at expects numbers, got '" + text + "'");
        }
    }

    @Override
    public Integer call() throws Exception {
        Running running;
        try {
            running = start();
        } catch (IllegalArgumentException e) {
            System.err.println("agent: " + e.getMessage());
            return 2;
        } catch (org.robograph.agent.can.CanBusException e) {
            System.err.println("agent: CAN bus: " + e.getMessage());
            return 1;
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
            System.err.println("agent: cannot connect to the broker " + broker + ": "
                    + (e.getCause() != null ? e.getCause().getMessage() : e.getMessage()));
            return 1;
        }
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            running.close();
            stop.countDown();
        }, "agent-shutdown"));
        System.out.printf(Locale.ROOT, "agent %s: %d modules and %s/dispatch connected to %s%s%n", robot,
                running.agent().modules().size(), robot, broker, sim != null ? " (simulated in " + sim + ")" : "");
        stop.await();
        return 0;
    }

    public static void main(String[] args) {
        // quiet by default: warnings on stderr (-Djipc.log.level=INFO for more)
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("logback.configurationFile", "jipc-broker-logback.xml");
        }
        if (System.getProperty("jipc.log.level") == null) {
            System.setProperty("jipc.log.level", "WARN");
        }
        System.exit(new CommandLine(new AgentCli()).execute(args));
    }
}
