package org.robograph.jipc.broker;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.robograph.jipc.testutil.Brokers;
import org.robograph.jipc.testutil.RawClient;

import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.Random;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;

/** Hostile input: errors answered, other clients served, no connection leaked. */
class BadInputTest {
    private BrokerServer broker;
    private RawClient bystanderSub;
    private RawClient bystanderPub;

    @BeforeEach
    void start() throws Exception {
        broker = BrokerServer.start(Brokers.config().maxFrame(4096).build());
        bystanderSub = RawClient.hello(broker.port(), "bystander/sub");
        bystanderPub = RawClient.hello(broker.port(), "bystander/pub");
        bystanderSub.send("{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"Tick\"}");
        bystanderSub.barrier();
    }

    @AfterEach
    void stop() throws Exception {
        bystanderSub.close();
        bystanderPub.close();
        broker.close();
    }

    /** The bystanders still talk through the broker. */
    private void othersAreServed(int n) throws Exception {
        bystanderPub.send("{\"op\":\"pub\",\"type\":\"Tick\",\"data\":{\"n\":" + n + "}}");
        assertThat(bystanderSub.receive("msg").path("data").path("n").asInt()).isEqualTo(n);
    }

    private void noLeakedConnections() throws InterruptedException {
        Brokers.await("only the two bystanders connected", Duration.ofSeconds(5),
                () -> broker.metrics().connections() == 2);
    }

    static Stream<Arguments> badFrames() {
        byte[] invalidUtf8 = "{\"op\":\"ping\",\"t\":\"\u00ff\u00fe\"}".getBytes(StandardCharsets.ISO_8859_1);
        return Stream.of(
                Arguments.of("invalid UTF-8", invalidUtf8, "bad_frame"),
                Arguments.of("invalid JSON", bytes("{\"op\":"), "bad_frame"),
                Arguments.of("not an object", bytes("[1,2,3]"), "bad_frame"),
                Arguments.of("a bare string", bytes("\"pub\""), "bad_frame"),
                Arguments.of("empty body", new byte[0], "bad_frame"),
                Arguments.of("unknown op", bytes("{\"op\":\"explode\"}"), "unknown_op"),
                Arguments.of("missing op", bytes("{\"type\":\"T\"}"), "missing_field"),
                Arguments.of("missing type", bytes("{\"op\":\"pub\",\"data\":{}}"), "missing_field"),
                Arguments.of("missing data", bytes("{\"op\":\"pub\",\"type\":\"T\"}"), "missing_field"),
                Arguments.of("wrong field type", bytes("{\"op\":\"sub\",\"sid\":1,\"type\":\"T\"}"), "invalid_field"),
                Arguments.of("huge nesting", bytes("{\"op\":\"pub\",\"type\":\"T\",\"data\":" + "[".repeat(1500)
                        + "]".repeat(1500) + "}"), "bad_frame"));
    }

    private static byte[] bytes(String s) {
        return s.getBytes(StandardCharsets.UTF_8);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("badFrames")
    void badFrameIsAnsweredAndConnectionKeepsWorking(String what, byte[] body, String code) throws Exception {
        try (RawClient c = RawClient.hello(broker.port(), "victim")) {
            c.sendBytes(body);
            JsonNode e = c.receive("error");
            assertThat(e.path("code").asText()).isEqualTo(code);
            assertThat(e.path("message").asText()).isNotEmpty();
            c.barrier();
            othersAreServed(1);
        }
        noLeakedConnections();
    }

    @Test
    void oversizeLengthIsRefusedAndClosed() throws Exception {
        try (RawClient c = RawClient.hello(broker.port(), "big")) {
            c.sendRaw(ByteBuffer.allocate(4).putInt(5000).array());
            JsonNode e = c.receive("error");
            assertThat(e.path("code").asText()).isEqualTo("frame_too_large");
            assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
        }
        othersAreServed(2);
        noLeakedConnections();
    }

    @Test
    void truncatedFrameThenDisconnectLeaksNothing() throws Exception {
        try (RawClient c = RawClient.hello(broker.port(), "truncated")) {
            c.sendRaw(ByteBuffer.allocate(10).putInt(100).put("{\"op\"".getBytes(StandardCharsets.US_ASCII)).array());
            othersAreServed(3);
        }
        noLeakedConnections();
        assertThat(broker.clientNames()).doesNotContain("truncated");
    }

    @Test
    void truncatedFrameIsClosedByIdleTimeout() throws Exception {
        broker.close();
        broker = BrokerServer.start(Brokers.config().idleTimeout(Duration.ofMillis(300)).build());
        try (RawClient c = new RawClient(broker.port())) {
            c.sendRaw(ByteBuffer.allocate(6).putInt(100).put((byte) '{').put((byte) '"').array());
            assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
        }
        Brokers.await("connection closed", Duration.ofSeconds(5), () -> broker.metrics().connections() == 0);
        bystanderSub.close();
        bystanderPub.close();
        bystanderSub = RawClient.hello(broker.port(), "bystander/sub");
        bystanderPub = RawClient.hello(broker.port(), "bystander/pub");
    }

    @Test
    void repeatedGarbageClosesTheConnection() throws Exception {
        try (RawClient c = RawClient.hello(broker.port(), "noisy")) {
            for (int i = 0; i < 20; i++) {
                c.send("not json " + i);
            }
            JsonNode last = c.receiveMatching(n -> "too_many_errors".equals(n.path("code").asText()));
            assertThat(last.path("op").asText()).isEqualTo("error");
            assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
        }
        othersAreServed(4);
        noLeakedConnections();
    }

    @Test
    void floodOfRandomBytesIsSurvived() throws Exception {
        Random random = new Random(42);
        for (int round = 0; round < 20; round++) {
            try (RawClient c = new RawClient(broker.port())) {
                byte[] garbage = new byte[64 * 1024];
                random.nextBytes(garbage);
                try {
                    c.sendRaw(garbage);
                } catch (java.io.IOException closedEarly) {
                    // the broker may already have closed it: that is the point
                }
                assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
            }
            othersAreServed(100 + round);
        }
        noLeakedConnections();
        assertThat(broker.metrics().protocolErrors()).isPositive();
    }
}
