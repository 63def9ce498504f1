package org.robograph.sim.cli;

import java.net.InetAddress;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.robograph.agent.can.socketcand.SocketcandServer;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.run.Simulation;
import org.robograph.sim.run.SimulatorSupportProvider;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.SimClock;
import org.robograph.sim.world.World;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * A simulated robot in a process of its own, in real time: its CAN devices on a loopback network served
 * over TCP with the socketcand protocol, so that an agent in another process connects with
 * {@code --can socketcand:HOST:PORT}; optionally its {@code robot/sim} client (ground truth, people) on a
 * broker. {@code java -cp <sim class path> org.robograph.sim.cli.SimCli --world office --socketcand-port 29536}.
 */
@Command(name = "sim", mixinStandardHelpOptions = true, description = "Simulate one robot, serving its CAN bus over socketcand.")
public final class SimCli implements Callable<Integer> {
    @Option(names = "--world", defaultValue = "office", description = "world YAML file or office | exhibition")
    String world;

    @Option(names = "--robot", defaultValue = "r1", description = "robot name")
    String robot;

    @Option(names = "--robot-at", paramLabel = "X,Y[,DEG]", description = "start pose (default: the dock)")
    String robotAt;

    @Option(names = "--socketcand-port", defaultValue = "29536", description = "TCP port of the socketcand server (0: any)")
    int port;

    @Option(names = "--bind", defaultValue = "127.0.0.1", description = "address of the socketcand server")
    String bind;

    @Option(names = "--broker", paramLabel = "HOST:PORT", description = "publish ground_truth and people as ROBOT/sim")
    String broker;

    @Option(names = "--token", description = "token for the broker")
    String token;

    /** A running simulated robot and its socketcand server. */
    public record Running(Simulation simulation, SocketcandServer server) implements AutoCloseable {
        @Override
        public void close() {
            server.close();
            simulation.close();
        }
    }

    public Running start() throws Exception {
        World w = SimulatorSupportProvider.world(world);
        Pose at = robotAt != null ? pose(robotAt) : w.points(NamedPoint.Kind.DOCK).stream().findFirst()
                .map(p -> new Pose(p.position().x(), p.position().y(), p.heading())).orElse(new Pose(1, 1, 0));
        Simulation sim = new Simulation(w, SimClock.realTime(Simulation.epoch()));
        try {
            Simulation.SimulatedRobot r = sim.addRobot(robot, at);
            if (broker != null) {
                int colon = broker.lastIndexOf(':');
                sim.connect(broker.substring(0, colon), Integer.parseInt(broker.substring(colon + 1)), Optional.ofNullable(token));
            }
            SocketcandServer server = SocketcandServer.start(r.network(), "can0", InetAddress.getByName(bind), port);
            sim.start();
            return new Running(sim, server);
        } catch (Exception | Error e) {
            sim.close();
            throw e;
        }
    }

    static Pose pose(String text) {
        String[] p = text.split(",");
        return new Pose(Double.parseDouble(p[0].trim()), Double.parseDouble(p[1].trim()),
                p.length > 2 ? Math.toRadians(Double.parseDouble(p[2].trim())) : 0);
    }

    @Override
    public Integer call() throws Exception {
        Running running = start();
        CountDownLatch stop = new CountDownLatch(1);
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            running.close();
            stop.countDown();
        }));
        System.out.printf(Locale.ROOT, "sim: robot %s in %s, CAN bus can0 over socketcand on %s:%d%n", robot, world, bind,
                running.server().port());
        stop.await();
        return 0;
    }

    public static void main(String[] args) {
        System.exit(new CommandLine(new SimCli()).execute(args));
    }
}
