package org.robograph.sim.cli;

import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.dispatch.cli.RunCommand;
import org.robograph.dispatch.runner.InvalidInputException;
import org.robograph.dispatch.runner.Json;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetFormatException;
import org.robograph.nets.xml.NetReader;
import org.robograph.sim.run.SimulatedRun;
import org.robograph.sim.run.SimulatorSupportProvider;
import org.robograph.sim.world.World;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./robograph run NET --sim}: the offline runner's contract (same trace, same exit codes) with the
 * net running on one simulated robot through the real stack and an embedded broker.
 */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = {"Run a net on one simulated robot (embedded broker, agent, simulator) and trace it as JSON lines.",
            "Exit 0 when the net ends ok, 1 when it ends otherwise or not within --wall-timeout, 2 for invalid input."})
public final class SimRunCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "NET.xml", description = "the net to run")
    Path netFile;

    @Option(names = "--sim", required = true, description = "run on a simulated robot (required: without it, 'run' is the offline runner)")
    boolean sim;

    @Option(names = "--world", defaultValue = "office", description = "world YAML file or office | exhibition (default: ${DEFAULT-VALUE})")
    String world;

    @Option(names = "--robot-at", paramLabel = "X,Y[,DEG]", description = "start pose (default: the world's dock)")
    String robotAt;

    @Option(names = "--speed", defaultValue = "10", description = "simulated seconds per wall second (default: ${DEFAULT-VALUE})")
    double speed;

    @Option(names = "--wall-timeout", defaultValue = "600", description = "give up after this many wall seconds (default: ${DEFAULT-VALUE})")
    double wallTimeout;

    @Option(names = "--arg", paramLabel = "NAME=VALUE", description = "a parameter; VALUE as JSON when it parses, else a string (repeatable)")
    List<String> args = new ArrayList<>();

    @Option(names = "--nets", paramLabel = "DIR", description = "a folder of *.net.xml for sub-nets (repeatable)")
    List<Path> netDirs = new ArrayList<>();

    @Option(names = "--trace", paramLabel = "FILE|-", description = "write the trace here ('-' for standard output)")
    String trace;

    @Option(names = "--log", paramLabel = "FILE", description = "write the robot dispatcher's log (*.log.xml) here, for 'log' and 'ide --play'")
    Path log;

    @Override
    public Integer call() throws Exception {
        PrintWriter err = new PrintWriter(new OutputStreamWriter(System.err, StandardCharsets.UTF_8), true);
        PetriNet net;
        Map<String, Object> argValues;
        SimulatedRun.Options options;
        try {
            argValues = RunCommand.parseArgs(args);
            net = NetReader.read(netFile);
            World w = SimulatorSupportProvider.world(world);
            options = SimulatedRun.Options.in(w).speed(speed).wallTimeout(wallTimeout);
            if (robotAt != null) {
                options = options.at(SimCli.pose(robotAt));
            }
        } catch (NetFormatException e) {
            e.problems().forEach(err::println);
            return 2;
        } catch (InvalidInputException | IllegalArgumentException e) {
            err.println("robograph run: " + e.getMessage());
            return 2;
        } catch (Exception e) {
            err.println("robograph run: cannot load world '" + world + "': " + e.getMessage());
            return 2;
        }
        Writer traceOut;
        try {
            traceOut = trace == null ? null : trace.equals("-")
                    ? new OutputStreamWriter(System.out, StandardCharsets.UTF_8)
                    : Files.newBufferedWriter(Path.of(trace), StandardCharsets.UTF_8);
        } catch (java.io.IOException e) {
            err.println("robograph run: cannot write the trace to " + trace + ": " + e);
            return 2;
        }
        try {
            SimulatedRun.Outcome outcome;
            try {
                outcome = SimulatedRun.run(options, net, argValues, LibraryNetSource.of(netDirs),
                        Optional.ofNullable(traceOut), Optional.ofNullable(log));
            } catch (java.io.UncheckedIOException e) {
                // the log file could not be opened (LogWriter says which)
                err.println("robograph run: " + e.getMessage() + ": " + e.getCause());
                return 2;
            }
            if (outcome.status().filter("rejected"::equals).isPresent()) {
                err.println("robograph run: rejected: " + outcome.error().orElse(""));
                return 2;
            }
            if (outcome.status().isEmpty()) {
                err.println("robograph run: " + net.name() + " has not ended: " + outcome.error().orElse(""));
                return 1;
            }
            err.println("robograph run: " + net.name() + " ended " + outcome.status().get() + " at t="
                    + Json.seconds(outcome.simulatedSeconds()) + " (simulated), result "
                    + Json.write(outcome.result().orElse(null)) + outcome.error().map(e -> ", error: " + e).orElse(""));
            return outcome.ok() ? 0 : 1;
        } finally {
            if (traceOut != null) {
                traceOut.flush();
                if (!trace.equals("-")) {
                    traceOut.close();
                }
            }
        }
    }

    public static void main(String[] argv) {
        // quiet by default: warnings on stderr (-Djipc.log.level=INFO for more)
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("logback.configurationFile", "jipc-broker-logback.xml");
        }
        if (System.getProperty("jipc.log.level") == null) {
            System.setProperty("jipc.log.level", "WARN");
        }
        System.exit(new CommandLine(new SimRunCommand()).execute(argv));
    }
}
