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
 * acknowledged message was delivered, and none reached the subscriber's handler twice.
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
                if (i == 1000 || i == 2000) {
                    broker.close();
                    broker = BrokerServer.start(Brokers.config().port(port).build());
                }
            }
            CompletableFuture.allOf(acks.toArray(CompletableFuture[]::new)).get(30, TimeUnit.SECONDS);
            // an ack with delivered=0 means the subscriber had not re-subscribed yet: a reliable sender
            // publishes those again (new mid); everything acked with delivered>=1 must arrive exactly once
            int retried = 0;
            for (int i = 0; i < total; i++) {
                int delivered = acks.get(i).join();
                while (delivered == 0) {
                    retried++;
                    delivered = pub.publishAcked("Count", Map.of("i", i)).get(5, TimeUnit.SECONDS);
                }
            }
            assertThat(retried).as("publishes that found no subscriber during restarts").isLessThan(total / 2);
            Brokers.await("all handled", Duration.ofSeconds(10), () -> handled.size() == total);
            assertThat(handled.values()).allSatisfy(n -> assertThat(n.get()).as("times handled").isEqualTo(1));
        } finally {
            pub.close();
            sub.close();
            broker.close();
        }
    }
}
