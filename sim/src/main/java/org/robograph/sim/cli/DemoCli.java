package org.robograph.sim.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.robograph.sim.demo.Demo;
import org.robograph.sim.demo.SurveillanceScenario;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code ./robograph demo}: the main job. Starts the broker (loopback, generated ACL and tokens), the web
 * monitor gateway, a simulation with N robots and their agents, and the fleet dispatcher running the scenario;
 * prints a status line per robot every few seconds and a summary at the end. Exit 0 on a clean run, 1 when
 * something failed, 2 for bad options.
 */
@Command(name = "demo", mixinStandardHelpOptions = true,
        description = "Run the fleet demo: broker, simulated robots with their agents, fleet dispatcher, web monitor.")
public final class DemoCli implements Callable<Integer> {
    @Option(names = "--robots", description = "number of robots (default 3; 1 for the tour)")
    Integer robots;

    @Option(names = "--scenario", defaultValue = "surveillance", description = "surveillance | tour (default ${DEFAULT-VALUE})")
    String scenario;

    @Option(names = "--speed", defaultValue = "1", description = "simulated seconds per wall second (default ${DEFAULT-VALUE})")
    double speed;

    @Option(names = "--duration", paramLabel = "SECONDS", description = "stop after this many simulated seconds (default: run until Ctrl-C)")
    Double duration;

    @Option(names = "--headless", description = "no IDE monitor, even when a display is available")
    boolean headless;

    @Option(names = "--summary", paramLabel = "FILE", description = "also write the summary as JSON to FILE")
    Path summary;

    @Option(names = "--port", defaultValue = "0", description = "broker port (default: any free port)")
    int port;

    @Option(names = "--http-port", defaultValue = "8080", description = "web monitor port, a free one if busy (default ${DEFAULT-VALUE}; 0: any)")
    int httpPort;

    @Option(names = "--kill", paramLabel = "ROBOT@SECONDS", description = "kill ROBOT's agent at that simulated time (repeatable), e.g. r3@40")
    List<String> kill = new ArrayList<>();

    @Option(names = "--revive", paramLabel = "ROBOT@SECONDS", description = "start a killed ROBOT's agent again at that simulated time (repeatable): the fleet reinstates it")
    List<String> revive = new ArrayList<>();

    @Option(names = "--lost-after", defaultValue = "" + SurveillanceScenario.LOST_AFTER, paramLabel = "SECONDS",
            description = "simulated seconds without a robot's heartbeat before the fleet gives its route to the nearest robot (default ${DEFAULT-VALUE})")
    double lostAfter;

    @Option(names = "--processes", description = "run the broker, the simulator, each robot's agent and the fleet as separate OS processes")
    boolean processes;

    @Option(names = "--status-every", defaultValue = "3", paramLabel = "SECONDS", description = "wall seconds between status lines (default ${DEFAULT-VALUE})")
    double statusEvery;

    private final PrintStream out;
    private final CountDownLatch stop;

    public DemoCli() {
        this(System.out, null);
    }

    /** For tests: output to {@code out}; the run ends early when {@code stop} is counted down (null: on Ctrl-C). */
    public DemoCli(PrintStream out, CountDownLatch stop) {
        this.out = out;
        this.stop = stop;
    }

    @Override
    public Integer call() throws Exception {
        int n = robots != null ? robots : scenario.equals("tour") ? 1 : 3;
        if (n < 1 || speed <= 0 || (duration != null && duration <= 0) || statusEvery <= 0 || lostAfter <= 0) {
            throw new CommandLine.ParameterException(new CommandLine(this),
                    "--robots must be at least 1, --speed, --duration, --status-every and --lost-after positive");
        }
        if (!scenario.equals("surveillance") && !scenario.equals("tour")) {
            throw new CommandLine.ParameterException(new CommandLine(this), "--scenario: surveillance or tour, not '" + scenario + "'");
        }
        CountDownLatch stopSignal = stop != null ? stop : new CountDownLatch(1);
        CountDownLatch finished = new CountDownLatch(1);
        AtomicInteger exit = new AtomicInteger(1);
        // Ctrl-C (SIGINT) or SIGTERM: stop the run, let it print its summary, and exit with the run's code
        // instead of the signal's (halt, because the JVM would otherwise exit with 128 + signal)
        Thread hook = new Thread(() -> {
            stopSignal.countDown();
            try {
                if (finished.await(15, TimeUnit.SECONDS)) {
                    out.flush();
                    Runtime.getRuntime().halt(exit.get());
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }, "demo-shutdown");
        if (stop == null) {
            Runtime.getRuntime().addShutdownHook(hook);
        }
        try {
            Demo.Options options;
            try {
                options = new Demo.Options(n, scenario, speed, Optional.ofNullable(duration), headless, port, httpPort,
                        statusEvery, at(kill, "--kill"), lostAfter, processes, at(revive, "--revive"));
            } catch (IllegalArgumentException e) {
                throw new CommandLine.ParameterException(new CommandLine(this), e.getMessage());
            }
            Map<String, Object> s = new Demo(options, out).run(stopSignal);
            if (summary != null) {
                new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValue(summary.toFile(), s);
                out.println("summary written to " + summary);
            }
            exit.set(Boolean.TRUE.equals(s.get("clean")) ? 0 : 1);
            return exit.get();
        } finally {
            finished.countDown();
            if (stop == null) {
                try {
                    Runtime.getRuntime().removeShutdownHook(hook);
                } catch (IllegalStateException e) {
                    // the JVM is already shutting down: the hook is running and waits for `finished`
                }
            }
        }
    }

    private Map<String, Double> at(List<String> values, String option) {
        Map<String, Double> k = new LinkedHashMap<>();
        for (String s : values) {
            int at = s.indexOf('@');
            try {
                k.put(s.substring(0, at), Double.parseDouble(s.substring(at + 1)));
            } catch (RuntimeException e) {
                throw new CommandLine.ParameterException(new CommandLine(this), option + ": ROBOT@SECONDS, not '" + s + "'");
            }
        }
        return k;
    }

    public static void main(String[] args) {
        // quiet by default: warnings on stderr, the demo's own lines on stdout (-Djipc.log.level=INFO for more)
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("logback.configurationFile", "jipc-broker-logback.xml");
        }
        if (System.getProperty("jipc.log.level") == null) {
            System.setProperty("jipc.log.level", "WARN");
        }
        System.exit(new CommandLine(new DemoCli()).execute(args));
    }
}
