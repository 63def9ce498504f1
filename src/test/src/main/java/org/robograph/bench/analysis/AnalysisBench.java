package org.robograph.bench.analysis;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.MemoryPoolMXBean;
import java.lang.management.MemoryType;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.function.IntFunction;
import org.robograph.nets.analysis.AnalysisReport;
import org.robograph.nets.analysis.Analyzer;
import org.robograph.nets.analysis.Limits;
import org.robograph.nets.analysis.ScalableNets;
import org.robograph.nets.model.PetriNet;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * States per second of the binary analyzer (the dispatcher's FiringRule, compiled into masks) on the scalable models:
 * dining philosophers N=5..12, token rings, and two nets of 100+ places explored up to
 * {@code --goal-states}. Each row is the fastest (wall time) of {@code --runs} explorations in this JVM (after
 * one more to warm up the JIT on the small, complete models); "first st/s" is the very first exploration of
 * the model, which also pays for JIT compilation and for the heap's first growth (on a VM whose fresh memory
 * is slow to fault in, that is most of the difference on the large ones). Wall and CPU time are both shown
 * because the machine may be shared: "st/cpu-s" is states per CPU-second of all exploring threads. "store"
 * is the analyzer's own arrays, "heap peak" the JVM's peak heap use over the whole run (post-exploration
 * passes included). The system load average before and after is printed too: on a shared machine both wall
 * and CPU time grow with it.
 */
@Command(name = "analysis", mixinStandardHelpOptions = true,
        description = "Reachability throughput (states/s) and memory on philosophers and token rings.")
public final class AnalysisBench implements Callable<Integer> {
    @Option(names = "--runs", defaultValue = "3", description = "explorations per model; the fastest is reported (default ${DEFAULT-VALUE})")
    int runs;

    @Option(names = "--goal-states", defaultValue = "10000000",
            description = "states to explore on the 100+-place nets (default ${DEFAULT-VALUE})")
    long goalStates;

    @Option(names = "--max-memory", defaultValue = "2G", description = "analyzer memory bound (default ${DEFAULT-VALUE})")
    String maxMemory;

    @Option(names = "--quick", description = "small models only (a smoke run)")
    boolean quick;

    @Option(names = "--threads", paramLabel = "N",
            description = "exploring threads (default: one per processor, at most " + Analyzer.MAX_DEFAULT_THREADS + ")")
    int threads = Analyzer.Options.defaultThreads();

    @Option(names = "--json", paramLabel = "FILE", description = "also write the rows as JSON")
    Path json;

    @Option(names = "--only", paramLabel = "TEXT", description = "run only the models whose name contains TEXT")
    String only = "";

    record Row(String model, int places, int transitions, long states, long edges, boolean complete, int threads,
               double seconds, double cpuSeconds, double statesPerSecond, double statesPerCpuSecond,
               double firstStatesPerSecond, double storeMiB) {
    }

    @Override
    public Integer call() throws IOException {
        long memory = Limits.parseSize(maxMemory);
        double loadBefore = ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        List<Row> rows = new ArrayList<>();
        int maxPhil = quick ? 8 : 12;
        for (int n = 5; n <= maxPhil; n++) {
            rows.add(measure("philosophers", n, ScalableNets::philosophers, Long.MAX_VALUE, memory));
        }
        for (int n : quick ? new int[] {8, 12} : new int[] {8, 12, 16, 18}) {
            rows.add(measure("token_ring", n, ScalableNets::tokenRing, Long.MAX_VALUE, memory));
        }
        if (!quick) {
            rows.add(measure("philosophers", 20, ScalableNets::philosophers, goalStates, memory));
            rows.add(measure("token_ring", 34, ScalableNets::tokenRing, goalStates, memory));
        }
        rows.removeIf(java.util.Objects::isNull);
        long heapPeak = heapPeak();
        System.out.printf(Locale.ROOT, "%-16s %6s %5s %10s %11s %4s %3s %8s %8s %10s %10s %10s %9s%n",
                "model", "places", "trans", "states", "edges", "done", "thr", "wall s", "cpu s", "states/s", "st/cpu-s",
                "first st/s", "store MiB");
        for (Row r : rows) {
            System.out.printf(Locale.ROOT, "%-16s %6d %5d %10d %11d %4s %3d %8.3f %8.3f %10.0f %10.0f %10.0f %9.1f%n",
                    r.model(), r.places(), r.transitions(), r.states(), r.edges(), r.complete() ? "yes" : "no",
                    r.threads(), r.seconds(), r.cpuSeconds(), r.statesPerSecond(), r.statesPerCpuSecond(),
                    r.firstStatesPerSecond(), r.storeMiB());
        }
        double loadAfter = ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        System.out.printf(Locale.ROOT, "JVM heap peak %.1f MiB (max heap %.1f MiB), %d processors, load average %.1f"
                        + " before / %.1f after; binary semantics (FiringRule compiled into masks), guards and"
                        + " triggers abstracted%n",
                heapPeak / 1048576.0, Runtime.getRuntime().maxMemory() / 1048576.0,
                Runtime.getRuntime().availableProcessors(), loadBefore, loadAfter);
        if (json != null) {
            Map<String, Object> out = new LinkedHashMap<>();
            out.put("rows", rows);
            out.put("heap_peak_bytes", heapPeak);
            out.put("max_heap_bytes", Runtime.getRuntime().maxMemory());
            out.put("load_average_before", loadBefore);
            out.put("load_average_after", loadAfter);
            new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValue(json.toFile(), out);
        }
        return 0;
    }

    private Row measure(String family, int n, IntFunction<PetriNet> make, long maxStates, long memory) {
        if (!(family + "_" + n).contains(only)) {
            return null;
        }
        PetriNet net = make.apply(n);
        Analyzer.Options options = Analyzer.Options.defaults().withLimits(new Limits(maxStates, memory)).withThreads(threads);
        AnalysisReport best = null;
        AnalysisReport first = null;
        // a complete model is small: one more run first, only to warm up the JIT
        int warmUp = maxStates == Long.MAX_VALUE ? 1 : 0;
        for (int i = 0; i < Math.max(1, runs) + warmUp; i++) {
            AnalysisReport r = Analyzer.analyzeBinary(net, options);
            first = first == null ? r : first;
            if (i >= warmUp && (best == null || r.seconds() < best.seconds())) {
                best = r;
            }
        }
        return new Row(family + "_" + n, net.places().size(), net.transitions().size(), best.states(), best.edges(),
                best.complete(), threads, best.seconds(), best.cpuSeconds(),
                best.states() / Math.max(1e-9, best.seconds()), best.states() / Math.max(1e-9, best.cpuSeconds()),
                first.states() / Math.max(1e-9, first.seconds()), best.memoryBytes() / 1048576.0);
    }

    private static long heapPeak() {
        long sum = 0;
        for (MemoryPoolMXBean pool : ManagementFactory.getMemoryPoolMXBeans()) {
            if (pool.getType() == MemoryType.HEAP && pool.getPeakUsage() != null) {
                sum += pool.getPeakUsage().getUsed();
            }
        }
        return sum;
    }
}
