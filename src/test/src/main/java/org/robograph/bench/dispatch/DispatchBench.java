package org.robograph.bench.dispatch;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import org.openjdk.jmh.results.Result;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.ChainedOptionsBuilder;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;
import org.openjdk.jmh.util.Statistics;
import org.robograph.dispatch.runner.Json;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code ./robograph bench dispatch}: runs {@link DispatchBenchmarks} with JMH and prints the numbers against the goals. */
@Command(name = "dispatch", mixinStandardHelpOptions = true,
        description = {"Dispatcher benchmarks (JMH): (a) firings/s on a 1,000-transition cyclic net,",
            "(b) event-to-published-action latency, (c) one broadcast to 10,000 instances."})
public final class DispatchBench implements Callable<Integer> {
    @Option(names = "--quick", description = "short iterations (for a smoke run)")
    boolean quick;

    @Option(names = "--forks", defaultValue = "1", description = "JMH forks (0 runs in this JVM)")
    int forks;

    @Option(names = "--json", paramLabel = "FILE", description = "also write the numbers as JSON")
    Path json;

    @Override
    public Integer call() throws RunnerException, IOException {
        ChainedOptionsBuilder o = new OptionsBuilder()
                .include(DispatchBenchmarks.class.getName().replace(".", "\\.") + "\\.")
                .forks(forks)
                .warmupIterations(quick ? 1 : 3)
                .warmupTime(TimeValue.seconds(quick ? 1 : 2))
                .measurementIterations(quick ? 2 : 5)
                .measurementTime(TimeValue.seconds(quick ? 1 : 2))
                .jvmArgsAppend("-Xmx1g")
                .shouldFailOnError(true);
        Collection<RunResult> results = new Runner(o.build()).run();
        Map<String, Object> numbers = new LinkedHashMap<>();
        List<String> lines = new ArrayList<>();
        boolean allMet = true;
        for (RunResult r : results) {
            String method = r.getParams().getBenchmark().substring(r.getParams().getBenchmark().lastIndexOf('.') + 1);
            String params = r.getParams().getParamsKeys().isEmpty() ? "" : " status=" + r.getParams().getParam("status");
            Result<?> primary = r.getPrimaryResult();
            Statistics st = primary.getStatistics();
            switch (method) {
                case "firingThroughput" -> {
                    double v = primary.getScore();
                    boolean met = v >= 1_000_000;
                    allMet &= met;
                    lines.add(String.format(Locale.ROOT, "(a) firing throughput, 1,000-transition ring%s: %,.0f firings/s  (goal >= 1,000,000: %s)",
                            params, v, met ? "met" : "NOT met"));
                    numbers.put("firings_per_second", v);
                }
                case "eventToPublishInLoop", "eventToPublishAcrossThreads" -> {
                    boolean inLoop = method.endsWith("InLoop");
                    double p50 = st.getPercentile(50);
                    double p99 = st.getPercentile(99);
                    double p999 = st.getPercentile(99.9);
                    boolean met = p99 <= 20;
                    if (inLoop) {
                        allMet &= met;
                    }
                    lines.add(String.format(Locale.ROOT, "(b) event -> published action, %s: p50 %.2f us, p99 %.2f us, p99.9 %.2f us  (goal p99 <= 20 us: %s)",
                            inLoop ? "inside the dispatcher loop" : "handed across threads", p50, p99, p999, met ? "met" : "NOT met"));
                    numbers.put(inLoop ? "latency_in_loop_us" : "latency_cross_thread_us", Map.of("p50", p50, "p99", p99, "p999", p999));
                }
                case "broadcastTo10k" -> {
                    double mean = st.getMean();
                    double p99 = st.getPercentile(99);
                    boolean met = mean <= 50;
                    if (params.contains("false")) {
                        allMet &= met;
                    }
                    lines.add(String.format(Locale.ROOT, "(c) one broadcast to 10,000 instances%s: mean %.2f ms, p99 %.2f ms  (goal <= 50 ms: %s)",
                            params, mean, p99, met ? "met" : "NOT met"));
                    numbers.put("broadcast_10k_ms" + params.replace(" status=", "_status_"), Map.of("mean", mean, "p99", p99));
                }
                default -> lines.add(method + ": " + primary);
            }
        }
        System.out.println();
        System.out.println("Dispatcher benchmarks (" + Runtime.getRuntime().availableProcessors() + " cores, "
                + System.getProperty("java.vm.name") + " " + System.getProperty("java.version") + ")");
        lines.forEach(l -> System.out.println("  " + l));
        if (json != null) {
            Files.writeString(json, Json.write(numbers));
        }
        return allMet ? 0 : 1;
    }
}
