package org.robograph.bench.fleet;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code ./robograph bench fleet [--robots 50] [--duration 60] [--speed 1] [--json FILE]}: N simulated
 * robots with their agents and dispatchers (each running a PATROL sent by the fleet's surveillance net) and
 * {@code fleet/dispatch}, in this process with an embedded broker (see {@link FleetRun}). Prints CPU use,
 * the message rate through the broker and how late the simulation clock's steps run; the goal is real
 * time held with every step less than 50 ms late. It also prints the GC's collections and time in the
 * measured window: on the 2-core machine the latest steps are those that wait for a GC pause.
 */
@Command(name = "fleet", mixinStandardHelpOptions = true,
        description = "N simulated robots with agents and dispatchers plus the fleet dispatcher in one process: CPU, broker messages/s, simulation clock lag.")
public final class FleetBench implements Callable<Integer> {
    @Option(names = "--robots", defaultValue = "50", description = "simulated robots (default ${DEFAULT-VALUE})")
    int robots;

    @Option(names = "--duration", defaultValue = "60", paramLabel = "SECONDS", description = "measured wall seconds (default ${DEFAULT-VALUE})")
    double duration;

    @Option(names = "--warmup", defaultValue = "10", paramLabel = "SECONDS", description = "wall seconds after the patrols start, not measured (default ${DEFAULT-VALUE})")
    double warmup;

    @Option(names = "--speed", defaultValue = "1", description = "simulated seconds per wall second (default ${DEFAULT-VALUE}: real time)")
    double speed;

    @Option(names = "--json", paramLabel = "FILE", description = "also write the numbers as JSON")
    Path json;

    private final PrintStream out;

    public FleetBench() {
        this(System.out);
    }

    FleetBench(PrintStream out) {
        this.out = out;
    }

    @Override
    public Integer call() throws Exception {
        FleetRun.Result r = FleetRun.run(new FleetRun.Options(robots, speed, warmup, duration), line -> {
            out.println(line);
            out.flush();
        });
        print(r);
        if (json != null) {
            new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValue(json.toFile(), r.toJson());
        }
        return 0;
    }

    private void print(FleetRun.Result r) {
        out.printf(Locale.ROOT, "%d robots at %.1fx, %.1f wall s measured (start-up %.1f s, all located after %.1f s), %d threads%n",
                r.robots(), r.speed(), r.wallSeconds(), r.startupSeconds(), r.locatedSeconds(), r.threads());
        out.printf(Locale.ROOT, "  CPU          %6.2f cores (%.0f %% of %d), process CPU time / wall time; load average %.1f%n",
                r.cpuCores(), 100 * r.cpuCores() / r.cores(), r.cores(), r.loadAverage());
        out.printf(Locale.ROOT, "  broker       %8.0f msgs/s in, %8.0f msgs/s out (drops %d, slow consumers %d)%n",
                r.msgsInPerSecond(), r.msgsOutPerSecond(), r.drops(), r.slowConsumers());
        out.printf(Locale.ROOT, "  sim clock    %.2fx achieved; step lateness p50 %.2f ms, p99 %.2f ms, max %.2f ms over %d steps; slipped %.2f s (%.2f s waiting for the bus)%n",
                r.achievedSpeed(), r.lagP50Micros() / 1000.0, r.lagP99Micros() / 1000.0, r.lagMaxMicros() / 1000.0, r.steps(),
                r.slippedSeconds(), r.busWaitSeconds());
        out.printf(Locale.ROOT, "  GC           %d collections, %.2f s (%s)%n",
                r.gcCount(), r.gcSeconds(), r.gc());
        out.printf(Locale.ROOT, "  patrols      %d of %d robots reached patrol points; %d points reached while measuring%n",
                r.robotsPatrolling(), r.robots(), r.pointsReached());
        out.println("  CPU s by thread:");
        for (Map.Entry<String, Double> e : r.cpuByThread().entrySet()) {
            out.printf(Locale.ROOT, "    %7.2f  %s%n", e.getValue(), e.getKey());
        }
        out.printf(Locale.ROOT, "goal: real time held, every step < 50 ms late: %s%n", r.realTimeHeld() ? "met" : "NOT met");
    }
}
