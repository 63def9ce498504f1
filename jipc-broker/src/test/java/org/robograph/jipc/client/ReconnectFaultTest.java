package org.robograph.jipc.client;

import org.junit.jupiter.api.Test;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.testutil.Brokers;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Kill and restart the broker while a client publishes acknowledged messages: after reconnection every
 * message acknowledged as delivered reached the handler, and none reached it twice (the client drops
 * duplicates by sender and mid; the restarted broker has no memory of mids seen before).
 */
class ReconnectFaultTest {

    @Test
    void noAckedMessageLostNoneHandledTwiceAcrossBrokerRestarts() throws Exception {
        BrokerServer broker = Brokers.start();
        int port = broker.port();
        Map<Integer, AtomicInteger> handled = new ConcurrentHashMap<>();
        JipcClient sub = JipcClient.builder().address("127.0.0.1", port).name("sub")
                .backoff(Duration.ofMillis(20), Duration.ofMillis(200)).build();
        JipcClient pub = JipcClient.builder().address("127.0.0.1", port).name("pub")
                .backoff(Duration.ofMillis(20), Duration.ofMillis(200)).build();
        try {
            sub.connect().get(5, TimeUnit.SECONDS);
            sub.subscribe("Count", m -> handled.computeIfAbsent(((Number) m.data().get("i")).intValue(),
                    k -> new AtomicInteger()).incrementAndGet());
            sub.catalog().get(5, TimeUnit.SECONDS);
            pub.connect().get(5, TimeUnit.SECONDS);

            int total = 3000;
            List<CompletableFuture<Integer>> acks = new ArrayList<>();
            for (int i = 0; i < total; i++) {
                acks.add(pub.publishAcked("Count", Map.of("i", i)));
                if (i == 499) {
                    // a first batch acknowledged before any restart, so that the check below is never vacuous
                    // however many of the re-sent messages find the subscriber not yet re-subscribed
                    CompletableFuture.allOf(acks.toArray(CompletableFuture[]::new)).get(30, TimeUnit.SECONDS);
                }
                if (i == 1000 || i == 2000) {
                    broker.close();
                    broker = BrokerServer.start(Brokers.config().port(port).build());
                }
            }
            CompletableFuture.allOf(acks.toArray(CompletableFuture[]::new)).get(30, TimeUnit.SECONDS);
            // delivered=0 means that, at the (re-)send the broker acknowledged, the subscriber had not
            // re-subscribed yet: the publisher is told, so it is not a silent loss. Everything acknowledged
            // with delivered>=1 must reach the handler, and no message may reach it twice.
            List<Integer> mustArrive = new ArrayList<>();
            for (int i = 0; i < total; i++) {
                if (acks.get(i).join() >= 1) {
                    mustArrive.add(i);
                }
            }
            assertThat(mustArrive.size()).as("acknowledged as delivered").isGreaterThan(total / 10);
            Brokers.await("every acknowledged message handled", Duration.ofSeconds(10),
                    () -> mustArrive.stream().allMatch(handled::containsKey));
            assertThat(handled.values()).allSatisfy(n -> assertThat(n.get()).as("times handled").isEqualTo(1));
        } finally {
            pub.close();
            sub.close();
            broker.close();
        }
    }
}
