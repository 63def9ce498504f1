package org.robograph.systest.jipc;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.LockSupport;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.client.JipcClient;

/**
 * The broker as a separate OS process, killed with SIGKILL twice while a client publishes acknowledged
 * messages: once the clients have reconnected, every message acknowledged as delivered reached the
 * subscriber's handler, and none reached it twice.
 */
@Tag("process")
class BrokerKillTest {
    private static final Duration DEADLINE = Duration.ofSeconds(30);

    @Test
    void noAckedMessageIsLostOrHandledTwiceWhenTheBrokerProcessIsKilled() throws Exception {
        int port = freePort();
        Process broker = startBroker(port);
        Map<Integer, AtomicInteger> handled = new ConcurrentHashMap<>();
        JipcClient sub = client(port, "sub");
        JipcClient pub = client(port, "pub");
        try {
            sub.connect().get(10, TimeUnit.SECONDS);
            sub.subscribe("Count", m -> handled.computeIfAbsent(((Number) m.data().get("i")).intValue(),
                    k -> new AtomicInteger()).incrementAndGet());
            sub.catalog().get(10, TimeUnit.SECONDS);
            pub.connect().get(10, TimeUnit.SECONDS);
            int total = 3000;
            List<CompletableFuture<Integer>> acks = new ArrayList<>();
            for (int i = 0; i < total; i++) {
                acks.add(pub.publishAcked("Count", Map.of("i", i)));
                if (i == 999) {
                    // the first thousand acknowledged before any kill, so that the check below is never vacuous
                    // however many of the re-sent messages find the subscriber not yet re-subscribed
                    CompletableFuture.allOf(acks.toArray(CompletableFuture[]::new)).get(DEADLINE.toSeconds(), TimeUnit.SECONDS);
                }
                if (i == 1000 || i == 2000) {
                    broker.destroyForcibly();
                    assertThat(broker.waitFor(DEADLINE.toSeconds(), TimeUnit.SECONDS)).as("broker killed").isTrue();
                    broker = startBroker(port);
                }
            }
            CompletableFuture.allOf(acks.toArray(CompletableFuture[]::new)).get(DEADLINE.toSeconds(), TimeUnit.SECONDS);
            List<Integer> mustArrive = new ArrayList<>();
            for (int i = 0; i < total; i++) {
                if (acks.get(i).join() >= 1) {
                    mustArrive.add(i);
                }
            }
            assertThat(mustArrive.size()).as("acknowledged as delivered").isGreaterThanOrEqualTo(1000);
            long until = System.nanoTime() + DEADLINE.toNanos();
            while (!mustArrive.stream().allMatch(handled::containsKey) && System.nanoTime() < until) {
                LockSupport.parkNanos(5_000_000);
            }
            assertThat(mustArrive).as("every message acknowledged as delivered reached the handler")
                    .allMatch(handled::containsKey);
            assertThat(handled.values()).allSatisfy(n -> assertThat(n.get()).as("times handled").isEqualTo(1));
        } finally {
            pub.close();
            sub.close();
            broker.destroyForcibly();
        }
    }

    private static JipcClient client(int port, String name) {
        return JipcClient.builder().address("127.0.0.1", port).name(name)
                .backoff(Duration.ofMillis(20), Duration.ofMillis(200)).build();
    }

    private static int freePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0)) {
            return s.getLocalPort();
        }
    }

    /** Starts {@code ./robograph broker}'s main in a JVM of its own and waits until it listens. */
    private static Process startBroker(int port) throws Exception {
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-XX:TieredStopAtLevel=1", "-cp", System.getProperty("java.class.path"),
                "org.robograph.jipc.broker.cli.BrokerCli", "--port", Integer.toString(port))
                .redirectError(ProcessBuilder.Redirect.INHERIT).start();
        CompletableFuture<Boolean> listening = CompletableFuture.supplyAsync(() -> {
            try (BufferedReader out = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
                for (String line = out.readLine(); line != null; line = out.readLine()) {
                    if (line.contains("listening on")) {
                        return true;
                    }
                }
                return false;
            } catch (IOException e) {
                return false;
            }
        });
        assertThat(listening.get(DEADLINE.toSeconds(), TimeUnit.SECONDS)).as("broker process listening").isTrue();
        return p;
    }
}
