package org.robograph.jipc.broker;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.testutil.Brokers;
import org.robograph.jipc.testutil.RawClient;

import java.io.BufferedOutputStream;
import java.io.DataOutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;

import static org.assertj.core.api.Assertions.assertThat;

/** A client that stops reading is conflated ({@code latest} types) or disconnected, and others keep up. */
class SlowConsumerTest {
    private static final int MESSAGES = 12_000;
    private static final String FILLER = "x".repeat(1000);

    private BrokerServer broker;
    private JipcClient fast;

    @BeforeEach
    void start() throws Exception {
        broker = BrokerServer.start(Brokers.config().outboundLimits(32 << 10, 128 << 10, 1 << 20).build());
        fast = JipcClient.builder().address("127.0.0.1", broker.port()).name("fast").build();
        fast.connect().get(5, TimeUnit.SECONDS);
    }

    @AfterEach
    void stop() {
        fast.close();
        broker.close();
    }

    private final AtomicLong fastReceived = new AtomicLong();

    /**
     * Publishes {@code MESSAGES} of about 1 KB in windows of 100, each window as fast as the socket allows,
     * waiting for the fast subscriber between windows (so that only the stalled one falls behind).
     */
    private void publish(String type, boolean define) throws Exception {
        try (Socket s = new Socket("127.0.0.1", broker.port());
             DataOutputStream out = new DataOutputStream(new BufferedOutputStream(s.getOutputStream(), 1 << 16))) {
            frame(out, "{\"op\":\"hello\",\"v\":1,\"name\":\"r1/nav\"}");
            if (define) {
                frame(out, "{\"op\":\"define\",\"type\":\"" + type + "\",\"latest\":true}");
            }
            for (int i = 0; i < MESSAGES; i++) {
                frame(out, "{\"op\":\"pub\",\"type\":\"" + type + "\",\"data\":{\"i\":" + i + ",\"f\":\"" + FILLER + "\"}}");
                if (i % 100 == 99) {
                    out.flush();
                    long want = i + 1;
                    Brokers.await("fast subscriber keeps up", Duration.ofSeconds(10), () -> fastReceived.get() >= want);
                }
            }
            frame(out, "{\"op\":\"ping\",\"t\":0}");
            out.flush();
            s.getInputStream().read();
        }
    }

    private static void frame(DataOutputStream out, String json) throws Exception {
        byte[] b = json.getBytes(StandardCharsets.UTF_8);
        out.writeInt(b.length);
        out.write(b);
    }

    private CountDownLatch fastSubscriber(String type, AtomicInteger outOfOrder) {
        CountDownLatch all = new CountDownLatch(MESSAGES);
        AtomicLong next = new AtomicLong();
        fast.subscribe(type, m -> {
            if (((Number) m.data().get("i")).longValue() != next.getAndIncrement()) {
                outOfOrder.incrementAndGet();
            }
            fastReceived.incrementAndGet();
            all.countDown();
        });
        return all;
    }

    @Test
    void latestTypeIsConflatedForAStalledReaderWhileOthersGetEverything() throws Exception {
        AtomicInteger outOfOrder = new AtomicInteger();
        CountDownLatch all = fastSubscriber("robot_pose", outOfOrder);
        try (RawClient stalled = new RawClient(broker.port(), 4096)) {
            stalled.send("{\"op\":\"hello\",\"v\":1,\"name\":\"stalled\"}");
            stalled.send("{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"robot_pose\"}");
            stalled.barrier();
            fast.catalog().get(5, TimeUnit.SECONDS);
            publish("robot_pose", true);
            assertThat(all.await(20, TimeUnit.SECONDS)).as("fast subscriber got every message").isTrue();
            assertThat(outOfOrder).hasValue(0);
            Brokers.await("conflation", Duration.ofSeconds(10), () -> broker.metrics().drops() > 0);
            int received = 0;
            int lastI = -1;
            while (lastI != MESSAGES - 1) {
                var m = stalled.receive("msg");
                received++;
                lastI = m.path("data").path("i").asInt();
            }
            assertThat(received).as("conflated: fewer than published, newest included").isLessThan(MESSAGES);
            assertThat(broker.metrics().slowConsumers()).isZero();
        }
    }

    @Test
    void stalledReaderOfOrdinaryTypeIsDisconnectedWhileOthersGetEverything() throws Exception {
        AtomicInteger outOfOrder = new AtomicInteger();
        CountDownLatch all = fastSubscriber("log", outOfOrder);
        try (RawClient stalled = new RawClient(broker.port(), 4096)) {
            stalled.send("{\"op\":\"hello\",\"v\":1,\"name\":\"stalled\"}");
            stalled.send("{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"log\"}");
            stalled.barrier();
            fast.catalog().get(5, TimeUnit.SECONDS);
            publish("log", false);
            assertThat(all.await(20, TimeUnit.SECONDS)).as("fast subscriber got every message").isTrue();
            assertThat(outOfOrder).hasValue(0);
            Brokers.await("slow consumer cut off", Duration.ofSeconds(10), () -> broker.metrics().slowConsumers() == 1);
            assertThat(stalled.closedByBroker(Duration.ofSeconds(10))).isTrue();
            Brokers.await("stalled client forgotten", Duration.ofSeconds(5),
                    () -> !broker.clientNames().contains("stalled"));
        }
    }
}
