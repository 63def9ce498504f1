package org.robograph.bench.broker;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import org.HdrHistogram.Histogram;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.LockSupport;

/**
 * {@code ./robograph bench broker}: one harness, the same 128-byte JSON payload and the same pattern for
 * every target (JIPC, Mosquitto with the HiveMQ client at QoS 0, NATS with jnats):
 * 1 to 1 throughput, 1 to 10 fan-out, and request/echo round trips at a fixed rate with latency
 * percentiles measured from the intended send time (no coordinated omission).
 */
@Command(name = "broker", mixinStandardHelpOptions = true,
        description = "Benchmark the JIPC broker against Mosquitto and NATS (installs and starts them).")
public final class BrokerBench implements Callable<Integer> {
    @Option(names = "--messages", description = "Messages for the 1->1 throughput run (default ${DEFAULT-VALUE}).")
    int messages = 1_000_000;

    @Option(names = "--fanout-messages", description = "Messages for the 1->10 run (default: messages / 10).")
    int fanoutMessages = -1;

    @Option(names = "--fanout", description = "Subscribers in the fan-out run (default ${DEFAULT-VALUE}).")
    int fanout = 10;

    @Option(names = "--size", description = "Payload bytes (default ${DEFAULT-VALUE}).")
    int size = 128;

    @Option(names = "--rate", description = "Requests per second in the latency run (default ${DEFAULT-VALUE}).")
    int rate = 10_000;

    @Option(names = "--latency-seconds", description = "Length of the latency run (default ${DEFAULT-VALUE}).")
    int latencySeconds = 5;

    @Option(names = "--targets", split = ",", description = "Targets to run (default ${DEFAULT-VALUE}).")
    List<String> targets = List.of("jipc", "mosquitto", "nats");

    @Option(names = "--json", paramLabel = "FILE", description = "Also write the JSON result here.")
    File json;

    @Override
    public Integer call() throws Exception {
        quietLogs();
        if (fanoutMessages < 0) {
            fanoutMessages = Math.max(1, messages / 10);
        }
        Map<String, Map<String, Object>> results = new LinkedHashMap<>();
        for (String t : targets) {
            try (BenchTarget target = target(t)) {
                System.err.println("bench: " + t + " ...");
                target.start();
                Map<String, Object> r = new LinkedHashMap<>();
                throughput(target, 1, Math.max(1, messages / 10), "warmup");
                r.put("throughput_1to1", throughput(target, 1, messages, "1to1"));
                r.put("fanout_1to" + fanout, throughput(target, fanout, fanoutMessages, "fanout"));
                r.put("latency", latency(target));
                results.put(t, r);
            }
        }
        Map<String, Object> out = new LinkedHashMap<>();
        out.put("params", Map.of("messages", messages, "fanoutMessages", fanoutMessages, "fanout", fanout,
                "payloadBytes", size, "rate", rate, "latencySeconds", latencySeconds,
                "cores", Runtime.getRuntime().availableProcessors()));
        out.put("results", results);
        out.put("ratios", ratios(results));
        printTable(results);
        String text = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT).writeValueAsString(out);
        System.out.println(text);
        if (json != null) {
            java.nio.file.Files.writeString(json.toPath(), text);
        }
        return 0;
    }

    private static BenchTarget target(String name) {
        return switch (name) {
            case "jipc" -> new JipcTarget();
            case "mosquitto" -> new MosquittoTarget();
            case "nats" -> new NatsTarget();
            default -> throw new IllegalArgumentException("unknown target " + name);
        };
    }

    /** A JSON object of exactly {@code size} bytes whose first field is a 10-digit sequence number. */
    private byte[] payload(long i) {
        byte[] b = new byte[size];
        byte[] head = String.format("{\"i\":\"%010d\",\"p\":\"", i).getBytes(StandardCharsets.US_ASCII);
        System.arraycopy(head, 0, b, 0, head.length);
        Arrays.fill(b, head.length, size - 2, (byte) 'x');
        b[size - 2] = '"';
        b[size - 1] = '}';
        return b;
    }

    private static long sequence(byte[] p) {
        long v = 0;
        for (int k = 6; k < 16; k++) {
            v = v * 10 + (p[k] - '0');
        }
        return v;
    }

    private Map<String, Object> throughput(BenchTarget target, int subscribers, int n, String label) throws Exception {
        String subject = "bench." + label;
        List<BenchTarget.Conn> subs = new ArrayList<>();
        AtomicLong[] counts = new AtomicLong[subscribers];
        long[] last = new long[subscribers];
        for (int s = 0; s < subscribers; s++) {
            BenchTarget.Conn c = target.connect(label + "-sub" + s);
            AtomicLong count = new AtomicLong();
            counts[s] = count;
            int idx = s;
            c.subscribe(subject, p -> {
                count.incrementAndGet();
                last[idx] = System.nanoTime();
            });
            c.sync();
            subs.add(c);
        }
        BenchTarget.Conn pub = target.connect(label + "-pub");
        pub.sync();
        byte[] payload = payload(0);
        long t0 = System.nanoTime();
        for (int i = 0; i < n; i++) {
            pub.publish(subject, payload);
        }
        long sent = System.nanoTime();
        long expected = (long) n * subscribers;
        long total = awaitCount(counts, expected);
        long end = Arrays.stream(last).max().orElse(sent);
        double seconds = (end - t0) / 1e9;
        pub.close();
        for (BenchTarget.Conn c : subs) {
            c.close();
        }
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("msgsPerSec", Math.round(total / seconds));
        r.put("received", total);
        r.put("expected", expected);
        r.put("seconds", Math.round(seconds * 1000) / 1000.0);
        if (!"warmup".equals(label)) {
            System.err.printf("bench: %s %s: %,d msg/s (%d/%d received)%n", target.name(), label, Math.round(total / seconds),
                    total, expected);
        }
        return r;
    }

    /** Waits until {@code expected} messages arrived or nothing arrived for 3 s; returns the count. */
    private static long awaitCount(AtomicLong[] counts, long expected) throws InterruptedException {
        long prev = -1;
        long stalledSince = System.nanoTime();
        while (true) {
            long total = 0;
            for (AtomicLong c : counts) {
                total += c.get();
            }
            if (total >= expected) {
                return total;
            }
            if (total != prev) {
                prev = total;
                stalledSince = System.nanoTime();
            } else if (System.nanoTime() - stalledSince > TimeUnit.SECONDS.toNanos(3)) {
                return total;
            }
            Thread.sleep(1);
        }
    }

    private Map<String, Object> latency(BenchTarget target) throws Exception {
        int total = rate * latencySeconds;
        int warm = total / 5;
        long interval = 1_000_000_000L / rate;
        long[] intended = new long[total];
        Histogram h = new Histogram(TimeUnit.SECONDS.toNanos(10), 3);
        AtomicLong answered = new AtomicLong();
        BenchTarget.Conn echo = target.connect("echo");
        echo.subscribe("bench.req", p -> {
            try {
                echo.publish("bench.resp", p);
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        echo.sync();
        BenchTarget.Conn req = target.connect("req");
        req.subscribe("bench.resp", p -> {
            long now = System.nanoTime();
            int id = (int) sequence(p);
            if (id >= warm && id < total) {
                h.recordValue(Math.max(0, now - intended[id]));
            }
            answered.incrementAndGet();
        });
        req.sync();
        long start = System.nanoTime() + TimeUnit.MILLISECONDS.toNanos(50);
        for (int i = 0; i < total; i++) {
            intended[i] = start + i * interval;
        }
        for (int i = 0; i < total; i++) {
            long wait;
            while ((wait = intended[i] - System.nanoTime()) > 0) {
                if (wait > 50_000) {
                    LockSupport.parkNanos(wait - 20_000);
                }
            }
            req.publish("bench.req", payload(i));
        }
        awaitCount(new AtomicLong[] {answered}, total);
        req.close();
        echo.close();
        Map<String, Object> r = new LinkedHashMap<>();
        r.put("rate", rate);
        r.put("samples", h.getTotalCount());
        r.put("answered", answered.get());
        r.put("p50_us", h.getValueAtPercentile(50) / 1000.0);
        r.put("p99_us", h.getValueAtPercentile(99) / 1000.0);
        r.put("p999_us", h.getValueAtPercentile(99.9) / 1000.0);
        r.put("max_us", h.getMaxValue() / 1000.0);
        System.err.printf("bench: %s latency p50 %.0f us p99 %.0f us p99.9 %.0f us (%d/%d answered)%n", target.name(),
                h.getValueAtPercentile(50) / 1000.0, h.getValueAtPercentile(99) / 1000.0,
                h.getValueAtPercentile(99.9) / 1000.0, answered.get(), total);
        return r;
    }

    @SuppressWarnings("unchecked")
    private static double metric(Map<String, Object> r, String section, String key) {
        Object s = r.get(section);
        if (!(s instanceof Map)) {
            return Double.NaN;
        }
        Object v = ((Map<String, Object>) s).get(key);
        return v instanceof Number n ? n.doubleValue() : Double.NaN;
    }

    private Map<String, Object> ratios(Map<String, Map<String, Object>> results) {
        Map<String, Object> out = new LinkedHashMap<>();
        Map<String, Object> jipc = results.get("jipc");
        if (jipc == null) {
            return out;
        }
        for (Map.Entry<String, Map<String, Object>> e : results.entrySet()) {
            if ("jipc".equals(e.getKey())) {
                continue;
            }
            Map<String, Object> peer = e.getValue();
            Map<String, Object> r = new LinkedHashMap<>();
            r.put("throughput_1to1", round(metric(jipc, "throughput_1to1", "msgsPerSec")
                    / metric(peer, "throughput_1to1", "msgsPerSec")));
            String f = "fanout_1to" + fanout;
            r.put(f, round(metric(jipc, f, "msgsPerSec") / metric(peer, f, "msgsPerSec")));
            for (String p : List.of("p50_us", "p99_us", "p999_us")) {
                r.put("latency_" + p, round(metric(jipc, "latency", p) / metric(peer, "latency", p)));
            }
            out.put("jipc/" + e.getKey(), r);
        }
        return out;
    }

    /** Runs this benchmark alone (same as {@code ./robograph bench broker}). */
    public static void main(String[] args) {
        quietLogs();
        System.exit(new picocli.CommandLine(new BrokerBench()).execute(args));
    }

    /** Client libraries log at WARN during the bench (the JIPC broker's logback file, on the class path). */
    public static void quietLogs() {
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("jipc.log.level", "WARN");
            System.setProperty("logback.configurationFile", "jipc-broker-logback.xml");
        }
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }

    private void printTable(Map<String, Map<String, Object>> results) {
        String f = "fanout_1to" + fanout;
        System.out.printf("%-10s %16s %18s %10s %10s %10s%n", "target", "1->1 msg/s", "1->" + fanout + " deliv/s",
                "p50 us", "p99 us", "p99.9 us");
        for (Map.Entry<String, Map<String, Object>> e : results.entrySet()) {
            Map<String, Object> r = e.getValue();
            System.out.printf("%-10s %,16.0f %,18.0f %10.1f %10.1f %10.1f%n", e.getKey(),
                    metric(r, "throughput_1to1", "msgsPerSec"), metric(r, f, "msgsPerSec"),
                    metric(r, "latency", "p50_us"), metric(r, "latency", "p99_us"), metric(r, "latency", "p999_us"));
        }
    }
}
