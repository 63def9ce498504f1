package org.robograph.jipc.client;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.protocol.ServerFrame;
import org.robograph.jipc.testutil.Brokers;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class JipcClientTest {
    private BrokerServer broker;
    private final List<JipcClient> clients = new ArrayList<>();

    @BeforeEach
    void start() throws Exception {
        broker = Brokers.start();
    }

    @AfterEach
    void stop() {
        clients.forEach(JipcClient::close);
        broker.close();
    }

    private JipcClient client(String name) throws Exception {
        JipcClient c = JipcClient.builder().address("127.0.0.1", broker.port()).name(name).build();
        clients.add(c);
        c.connect().get(5, TimeUnit.SECONDS);
        return c;
    }

    private static Message take(BlockingQueue<Message> q) throws InterruptedException {
        Message m = q.poll(5, TimeUnit.SECONDS);
        assertThat(m).as("message within 5 s").isNotNull();
        return m;
    }

    @Test
    void publishReachesSubscriberOffTheIoThread() throws Exception {
        JipcClient sub = client("viewer");
        JipcClient pub = client("r1/nav");
        BlockingQueue<Message> got = new LinkedBlockingQueue<>();
        BlockingQueue<String> threads = new LinkedBlockingQueue<>();
        sub.subscribe("robot_pose", m -> {
            threads.add(Thread.currentThread().getName());
            got.add(m);
        });
        assertThat(pub.publishAcked("Barrier", Map.of()).get(5, TimeUnit.SECONDS)).isZero();
        sub.catalog().get(5, TimeUnit.SECONDS);
        pub.publish("robot_pose", Map.of("x", 1.5, "name", "r1"));
        Message m = take(got);
        assertThat(m.from()).isEqualTo("r1/nav");
        assertThat(m.data()).containsEntry("x", 1.5).containsEntry("name", "r1");
        assertThat(threads.take()).startsWith("jipc-client-viewer").doesNotContain("-io");
    }

    @Test
    void acknowledgedPublishCountsReceiversAndAbsentReceiverFails() throws Exception {
        JipcClient a = client("r1/dispatch");
        JipcClient fleet = client("fleet/dispatch");
        a.subscribe("Run_Petri_Net", m -> { });
        a.catalog().get(5, TimeUnit.SECONDS);
        assertThat(fleet.publishAcked(Publication.to("r1/dispatch", "Run_Petri_Net", Map.of("net", "patrol")))
                .get(5, TimeUnit.SECONDS)).isEqualTo(1);
        CompletableFuture<Integer> absent = fleet.publishAcked(Publication.to("r7/dispatch", "Run_Petri_Net", Map.of()));
        assertThatThrownBy(() -> absent.get(5, TimeUnit.SECONDS)).hasCauseInstanceOf(JipcException.class)
                .cause().extracting(e -> ((JipcException) e).code()).isEqualTo("no_receiver");
    }

    @Test
    void queryGetsTheReplyOfOnQueryHandler() throws Exception {
        JipcClient server = client("r1/localize");
        JipcClient asker = client("r1/dispatch");
        server.onQuery("Where", q -> Map.of("x", 4, "asked", q.data().get("frame")));
        server.catalog().get(5, TimeUnit.SECONDS);
        Reply r = asker.query("Where", Map.of("frame", "map"), "r1/localize", Duration.ofSeconds(5))
                .get(5, TimeUnit.SECONDS);
        assertThat(r.from()).isEqualTo("r1/localize");
        assertThat(r.data()).containsEntry("x", 4).containsEntry("asked", "map");
    }

    @Test
    void queryWithoutAnswerTimesOut() throws Exception {
        JipcClient server = client("mute");
        JipcClient asker = client("asker");
        server.subscribe("Where", m -> { });
        server.catalog().get(5, TimeUnit.SECONDS);
        CompletableFuture<Reply> f = asker.query("Where", Map.of(), null, Duration.ofMillis(200));
        assertThatThrownBy(() -> f.get(5, TimeUnit.SECONDS)).isInstanceOf(ExecutionException.class)
                .hasCauseInstanceOf(TimeoutException.class);
    }

    @Test
    void closedSubscriptionStopsDelivery() throws Exception {
        JipcClient sub = client("sub");
        JipcClient pub = client("pub");
        BlockingQueue<Message> got = new LinkedBlockingQueue<>();
        Subscription s = sub.subscribe("T", got::add);
        sub.subscribe("Marker", got::add);
        sub.catalog().get(5, TimeUnit.SECONDS);
        s.close();
        sub.catalog().get(5, TimeUnit.SECONDS);
        pub.publish("T", Map.of());
        pub.publish("Marker", Map.of());
        assertThat(take(got).type()).isEqualTo("Marker");
    }

    @Test
    void defineAppearsInCatalogWithSchema() throws Exception {
        JipcClient nav = client("r1/nav");
        nav.define("robot_pose", Map.of("fields", Map.of("x", "number"), "required", List.of("x")), true, "pose");
        List<ServerFrame.CatalogEntry> cat = nav.catalog().get(5, TimeUnit.SECONDS);
        assertThat(cat).singleElement().satisfies(e -> {
            assertThat(e.type()).isEqualTo("robot_pose");
            assertThat(e.latest()).isTrue();
            assertThat(e.publishers()).containsExactly("r1/nav");
            assertThat(e.schema()).isPresent();
        });
        CompletableFuture<Integer> bad = nav.publishAcked("robot_pose", Map.of("x", "north"));
        assertThatThrownBy(() -> bad.get(5, TimeUnit.SECONDS)).cause()
                .extracting(e -> ((JipcException) e).code()).isEqualTo("invalid_data");
    }

    @Test
    void nameInUseFailsConnect() throws Exception {
        client("r1/dispatch");
        JipcClient second = JipcClient.builder().address("127.0.0.1", broker.port()).name("r1/dispatch").build();
        clients.add(second);
        assertThatThrownBy(() -> second.connect().get(5, TimeUnit.SECONDS)).cause()
                .extracting(e -> ((JipcException) e).code()).isEqualTo("name_in_use");
        assertThat(second.state()).isEqualTo(ConnectionState.CLOSED);
    }

    @Test
    void outboxFullWhileDisconnectedFailsLoudly() throws Exception {
        int port = broker.port();
        broker.close();
        JipcClient c = JipcClient.builder().address("127.0.0.1", port).name("lonely").outboxCapacity(3).build();
        clients.add(c);
        c.connect();
        c.publish("T", Map.of());
        c.publish("T", Map.of());
        c.publish("T", Map.of());
        assertThatThrownBy(() -> c.publish("T", Map.of())).isInstanceOf(OutboxFullException.class)
                .hasMessageContaining("disconnected");
    }

    @Test
    void stateListenersSeeConnectAndLoss() throws Exception {
        BlockingQueue<ConnectionState> states = new LinkedBlockingQueue<>();
        JipcClient c = JipcClient.builder().address("127.0.0.1", broker.port()).name("watched")
                .backoff(Duration.ofMillis(50), Duration.ofMillis(200)).build();
        clients.add(c);
        c.addStateListener((s, cause) -> states.add(s));
        c.connect().get(5, TimeUnit.SECONDS);
        assertThat(pollUntil(states, ConnectionState.CONNECTED)).isTrue();
        broker.dropAllConnections();
        assertThat(pollUntil(states, ConnectionState.DISCONNECTED)).isTrue();
        assertThat(pollUntil(states, ConnectionState.CONNECTED)).isTrue();
    }

    private static boolean pollUntil(BlockingQueue<ConnectionState> q, ConnectionState want) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
        while (System.nanoTime() < end) {
            ConnectionState s = q.poll(100, TimeUnit.MILLISECONDS);
            if (s == want) {
                return true;
            }
        }
        return false;
    }

    @Test
    void brokerMetricsAreReadable() throws Exception {
        JipcClient c = client("ops");
        Map<String, Object> m = c.brokerMetrics(Duration.ofSeconds(5)).get(5, TimeUnit.SECONDS);
        assertThat(m).containsKeys("connections", "msgsIn", "msgsOut", "drops", "refusals");
    }
}
