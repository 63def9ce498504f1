package org.robograph.jipc.broker;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.testutil.Brokers;
import org.robograph.jipc.testutil.RawClient;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** Every op and delivery rule of JIPC.md, spoken with raw frames. */
class BrokerProtocolTest {
    private BrokerServer broker;
    private final List<RawClient> clients = new ArrayList<>();

    @BeforeEach
    void start() throws Exception {
        broker = BrokerServer.start(Brokers.config().maxSubscriptions(5).build());
    }

    @AfterEach
    void stop() throws Exception {
        for (RawClient c : clients) {
            c.close();
        }
        broker.close();
    }

    private RawClient client(String name) throws Exception {
        RawClient c = RawClient.hello(broker.port(), name);
        clients.add(c);
        return c;
    }

    private RawClient raw() throws Exception {
        RawClient c = new RawClient(broker.port());
        clients.add(c);
        return c;
    }

    private static void sub(RawClient c, String sid, String type, String extra) throws Exception {
        c.send("{\"op\":\"sub\",\"sid\":\"" + sid + "\",\"type\":\"" + type + "\"" + extra + "}");
        c.barrier();
    }

    @Test
    void helloIsAnsweredByWelcome() throws Exception {
        RawClient c = raw();
        c.send("{\"op\":\"hello\",\"v\":1,\"name\":\"r1/nav\"}");
        JsonNode w = c.receive();
        assertThat(w.path("op").asText()).isEqualTo("welcome");
        assertThat(w.path("v").asInt()).isEqualTo(1);
        assertThat(w.path("name").asText()).isEqualTo("r1/nav");
        assertThat(w.path("maxFrame").asInt()).isEqualTo(1 << 20);
        assertThat(w.path("session").asText()).isNotEmpty();
        assertThat(w.path("server").asText()).startsWith("jipc-broker");
    }

    @Test
    void firstFrameOtherThanHelloIsRefusedAndClosed() throws Exception {
        RawClient c = raw();
        c.send("{\"op\":\"pub\",\"type\":\"T\",\"data\":{}}");
        assertThat(c.receive().path("code").asText()).isEqualTo("hello_required");
        assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
    }

    @Test
    void unsupportedVersionIsRefused() throws Exception {
        RawClient c = raw();
        c.send("{\"op\":\"hello\",\"v\":2,\"name\":\"a\"}");
        assertThat(c.receive().path("code").asText()).isEqualTo("unsupported_version");
        assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
    }

    @Test
    void secondClientWithNameInUseIsRefusedUntilFirstIsGone() throws Exception {
        RawClient first = client("r1/dispatch");
        RawClient second = raw();
        second.send("{\"op\":\"hello\",\"v\":1,\"name\":\"r1/dispatch\"}");
        assertThat(second.receive().path("code").asText()).isEqualTo("name_in_use");
        assertThat(second.closedByBroker(Duration.ofSeconds(5))).isTrue();
        first.close();
        Brokers.await("first gone", Duration.ofSeconds(5), () -> broker.clientNames().isEmpty());
        assertThat(client("r1/dispatch")).isNotNull();
    }

    @Test
    void senderIsStampedAndSpoofedFromIgnored() throws Exception {
        RawClient sub = client("viewer");
        RawClient pub = client("r1/nav");
        sub(sub, "s1", "robot_pose", "");
        pub.send("{\"op\":\"pub\",\"type\":\"robot_pose\",\"from\":\"fleet/dispatch\",\"data\":{\"x\":1.5}}");
        JsonNode m = sub.receive("msg");
        assertThat(m.path("from").asText()).isEqualTo("r1/nav");
        assertThat(m.path("type").asText()).isEqualTo("robot_pose");
        assertThat(m.path("data").path("x").asDouble()).isEqualTo(1.5);
        assertThat(m.path("seq").asLong()).isPositive();
        assertThat(m.path("ts").asLong()).isCloseTo(System.currentTimeMillis(), org.assertj.core.data.Offset.offset(10_000L));
        assertThat(m.has("to")).isFalse();
    }

    @Test
    void typePatternsMatchPrefixAndEverything() throws Exception {
        RawClient prefix = client("a");
        RawClient all = client("b");
        RawClient pub = client("c");
        sub(prefix, "s", "Petri_*", "");
        sub(all, "s", "*", "");
        pub.send("{\"op\":\"pub\",\"type\":\"robot_pose\",\"data\":{}}");
        pub.send("{\"op\":\"pub\",\"type\":\"Petri_Net_Status\",\"data\":{}}");
        assertThat(prefix.receive("msg").path("type").asText()).isEqualTo("Petri_Net_Status");
        assertThat(all.receive("msg").path("type").asText()).isEqualTo("robot_pose");
        assertThat(all.receive("msg").path("type").asText()).isEqualTo("Petri_Net_Status");
    }

    @Test
    void fromPatternFiltersSenders() throws Exception {
        RawClient sub = client("r1/dispatch");
        RawClient r1 = client("r1/nav");
        RawClient r2 = client("r2/nav");
        sub(sub, "s", "Done", ",\"from\":\"r1/*\"");
        r2.send("{\"op\":\"pub\",\"type\":\"Done\",\"data\":{\"n\":2}}");
        r2.barrier();
        r1.send("{\"op\":\"pub\",\"type\":\"Done\",\"data\":{\"n\":1}}");
        JsonNode m = sub.receive("msg");
        assertThat(m.path("from").asText()).isEqualTo("r1/nav");
        assertThat(sub.silentFor(Duration.ofMillis(100))).isTrue();
    }

    @Test
    void ownMessagesComeBackOnlyWithSelf() throws Exception {
        RawClient a = client("a");
        sub(a, "plain", "T", "");
        a.send("{\"op\":\"pub\",\"type\":\"T\",\"data\":{\"n\":1}}");
        sub(a, "mine", "U", ",\"self\":true");
        a.send("{\"op\":\"pub\",\"type\":\"U\",\"data\":{\"n\":2}}");
        JsonNode m = a.receive("msg");
        assertThat(m.path("type").asText()).isEqualTo("U");
    }

    @Test
    void addressedPublishReachesOnlyMatchingNames() throws Exception {
        RawClient d1 = client("r1/dispatch");
        RawClient d2 = client("r2/dispatch");
        RawClient n1 = client("r1/nav");
        RawClient fleet = client("fleet/dispatch");
        for (RawClient c : List.of(d1, d2, n1)) {
            sub(c, "s", "Run", "");
        }
        fleet.send("{\"op\":\"pub\",\"type\":\"Run\",\"to\":\"r2/dispatch\",\"data\":{\"k\":\"exact\"}}");
        fleet.send("{\"op\":\"pub\",\"type\":\"Run\",\"to\":\"r1/*\",\"data\":{\"k\":\"pattern\"}}");
        JsonNode m = d2.receive("msg");
        assertThat(m.path("to").asText()).isEqualTo("r2/dispatch");
        assertThat(m.path("data").path("k").asText()).isEqualTo("exact");
        assertThat(d1.receive("msg").path("data").path("k").asText()).isEqualTo("pattern");
        assertThat(n1.receive("msg").path("data").path("k").asText()).isEqualTo("pattern");
        assertThat(d2.silentFor(Duration.ofMillis(100))).isTrue();
    }

    @Test
    void messagesFromOneSenderArriveInOrder() throws Exception {
        RawClient sub = client("sub");
        RawClient pub = client("pub");
        sub(sub, "s", "N", "");
        for (int i = 0; i < 2000; i++) {
            pub.send("{\"op\":\"pub\",\"type\":\"N\",\"data\":{\"i\":" + i + "}}");
        }
        for (int i = 0; i < 2000; i++) {
            assertThat(sub.receive("msg").path("data").path("i").asInt()).isEqualTo(i);
        }
    }

    @Test
    void ackCountsReceivers() throws Exception {
        RawClient a = client("a");
        RawClient b = client("b");
        RawClient pub = client("p");
        sub(a, "s", "T", "");
        sub(b, "s", "T", "");
        pub.send("{\"op\":\"pub\",\"type\":\"T\",\"mid\":\"m1\",\"ack\":true,\"data\":{}}");
        JsonNode ack = pub.receive("ack");
        assertThat(ack.path("mid").asText()).isEqualTo("m1");
        assertThat(ack.path("delivered").asInt()).isEqualTo(2);
        pub.send("{\"op\":\"pub\",\"type\":\"Nobody\",\"mid\":7,\"ack\":true,\"data\":{}}");
        JsonNode none = pub.receive("ack");
        assertThat(none.path("mid").isInt()).isTrue();
        assertThat(none.path("delivered").asInt()).isZero();
    }

    @Test
    void addressedAckedPublishToAbsentReceiverFailsLoudly() throws Exception {
        RawClient pub = client("fleet/dispatch");
        pub.send("{\"op\":\"pub\",\"type\":\"Run\",\"to\":\"r9/dispatch\",\"mid\":\"m1\",\"ack\":true,\"data\":{}}");
        JsonNode e = pub.receive("error");
        assertThat(e.path("code").asText()).isEqualTo("no_receiver");
        assertThat(e.path("ref").asText()).isEqualTo("m1");
    }

    @Test
    void duplicateMidFromSameSenderIsDroppedButAckedAgain() throws Exception {
        RawClient sub = client("sub");
        RawClient pub = client("pub");
        RawClient other = client("other");
        sub(sub, "s", "T", "");
        pub.send("{\"op\":\"pub\",\"type\":\"T\",\"mid\":\"m1\",\"ack\":true,\"data\":{\"n\":1}}");
        pub.send("{\"op\":\"pub\",\"type\":\"T\",\"mid\":\"m1\",\"ack\":true,\"data\":{\"n\":1}}");
        assertThat(pub.receive("ack").path("delivered").asInt()).isEqualTo(1);
        assertThat(pub.receive("ack").path("delivered").asInt()).isEqualTo(1);
        other.send("{\"op\":\"pub\",\"type\":\"T\",\"mid\":\"m1\",\"data\":{\"n\":2}}");
        pub.send("{\"op\":\"pub\",\"type\":\"T\",\"data\":{\"n\":3}}");
        assertThat(sub.receive("msg").path("data").path("n").asInt()).isEqualTo(1);
        List<Integer> rest = List.of(sub.receive("msg").path("data").path("n").asInt(),
                sub.receive("msg").path("data").path("n").asInt());
        assertThat(rest).containsExactlyInAnyOrder(2, 3);
    }

    @Test
    void dataBreakingTheSchemaIsRejectedNamingTheField() throws Exception {
        RawClient sub = client("sub");
        RawClient pub = client("pub");
        sub(sub, "s", "robot_pose", "");
        pub.send("{\"op\":\"define\",\"type\":\"robot_pose\",\"latest\":true,\"doc\":\"pose\","
                + "\"schema\":{\"fields\":{\"x\":\"number\",\"id\":\"integer\",\"name\":\"string\"},\"required\":[\"x\"]}}");
        pub.send("{\"op\":\"pub\",\"type\":\"robot_pose\",\"mid\":\"bad1\",\"data\":{\"x\":\"far\"}}");
        JsonNode e1 = pub.receive("error");
        assertThat(e1.path("code").asText()).isEqualTo("invalid_data");
        assertThat(e1.path("message").asText()).contains("'x'").contains("number");
        assertThat(e1.path("ref").asText()).isEqualTo("bad1");
        pub.send("{\"op\":\"pub\",\"type\":\"robot_pose\",\"data\":{\"id\":1}}");
        assertThat(pub.receive("error").path("message").asText()).contains("'x' is required");
        pub.send("{\"op\":\"pub\",\"type\":\"robot_pose\",\"data\":{\"x\":2,\"id\":3,\"extra\":true}}");
        assertThat(sub.receive("msg").path("data").path("x").asInt()).isEqualTo(2);
    }

    @Test
    void defineWithUnknownFieldTypeIsInvalidSchema() throws Exception {
        RawClient pub = client("pub");
        pub.send("{\"op\":\"define\",\"type\":\"T\",\"schema\":{\"fields\":{\"x\":\"float128\"}}}");
        assertThat(pub.receive("error").path("code").asText()).isEqualTo("invalid_schema");
    }

    @Test
    void catalogListsTypesWithPublishersAndSubscribers() throws Exception {
        RawClient nav = client("r1/nav");
        RawClient viewer = client("web/viewer");
        nav.send("{\"op\":\"define\",\"type\":\"robot_pose\",\"latest\":true,\"doc\":\"where the robot is\","
                + "\"schema\":{\"fields\":{\"x\":\"number\"}}}");
        nav.barrier();
        sub(viewer, "s", "robot_*", "");
        viewer.send("{\"op\":\"catalog\",\"qid\":\"c1\"}");
        JsonNode c = viewer.receive("catalog");
        assertThat(c.path("qid").asText()).isEqualTo("c1");
        JsonNode t = c.path("types").get(0);
        assertThat(t.path("type").asText()).isEqualTo("robot_pose");
        assertThat(t.path("latest").asBoolean()).isTrue();
        assertThat(t.path("doc").asText()).isEqualTo("where the robot is");
        assertThat(t.path("schema").path("fields").path("x").asText()).isEqualTo("number");
        assertThat(t.path("publishers").get(0).asText()).isEqualTo("r1/nav");
        assertThat(t.path("subscribers").get(0).asText()).isEqualTo("web/viewer");
    }

    @Test
    void queryIsRoutedAndReplyReachesTheRequester() throws Exception {
        RawClient server = client("r1/localize");
        RawClient asker = client("r1/dispatch");
        sub(server, "s", "Where", "");
        asker.send("{\"op\":\"query\",\"type\":\"Where\",\"qid\":\"q1\",\"to\":\"r1/*\",\"data\":{\"frame\":\"map\"}}");
        JsonNode q = server.receive("msg");
        assertThat(q.path("qid").asText()).isEqualTo("q1");
        assertThat(q.path("from").asText()).isEqualTo("r1/dispatch");
        server.send("{\"op\":\"reply\",\"qid\":\"q1\",\"to\":\"r1/dispatch\",\"data\":{\"x\":3}}");
        JsonNode r = asker.receive("reply");
        assertThat(r.path("qid").asText()).isEqualTo("q1");
        assertThat(r.path("from").asText()).isEqualTo("r1/localize");
        assertThat(r.path("data").path("x").asInt()).isEqualTo(3);
    }

    @Test
    void replyToAQueryNeverReceivedIsRefused() throws Exception {
        RawClient asker = client("asker");
        RawClient intruder = client("intruder");
        RawClient server = client("server");
        sub(server, "s", "Where", "");
        asker.send("{\"op\":\"query\",\"type\":\"Where\",\"qid\":\"q1\",\"data\":{}}");
        server.receive("msg");
        intruder.send("{\"op\":\"reply\",\"qid\":\"q1\",\"to\":\"asker\",\"data\":{\"x\":666}}");
        assertThat(intruder.receive("error").path("code").asText()).isEqualTo("unknown_query");
        server.send("{\"op\":\"reply\",\"qid\":\"q1\",\"to\":\"asker\",\"data\":{\"x\":1}}");
        assertThat(asker.receive("reply").path("data").path("x").asInt()).isEqualTo(1);
    }

    @Test
    void queryWithoutReceiverFailsWithNoReceiver() throws Exception {
        RawClient asker = client("asker");
        asker.send("{\"op\":\"query\",\"type\":\"Where\",\"qid\":\"q9\",\"data\":{}}");
        JsonNode e = asker.receive("error");
        assertThat(e.path("code").asText()).isEqualTo("no_receiver");
        assertThat(e.path("ref").asText()).isEqualTo("q9");
    }

    @Test
    void unsubStopsDelivery() throws Exception {
        RawClient sub = client("sub");
        RawClient pub = client("pub");
        sub(sub, "s1", "T", "");
        sub(sub, "s2", "Marker", "");
        sub.send("{\"op\":\"unsub\",\"sid\":\"s1\"}");
        sub.barrier();
        pub.send("{\"op\":\"pub\",\"type\":\"T\",\"data\":{}}");
        pub.send("{\"op\":\"pub\",\"type\":\"Marker\",\"data\":{}}");
        assertThat(sub.receive("msg").path("type").asText()).isEqualTo("Marker");
    }

    @Test
    void pingIsAnsweredWithTheSameT() throws Exception {
        RawClient c = client("c");
        c.send("{\"op\":\"ping\",\"t\":{\"n\":[1,2]}}");
        JsonNode p = c.receive("pong");
        assertThat(p.path("t").path("n").get(1).asInt()).isEqualTo(2);
    }

    @Test
    void subscriptionsPerClientAreLimited() throws Exception {
        RawClient c = client("c");
        for (int i = 0; i < 5; i++) {
            c.send("{\"op\":\"sub\",\"sid\":\"s" + i + "\",\"type\":\"T" + i + "\"}");
        }
        c.send("{\"op\":\"sub\",\"sid\":\"s5\",\"type\":\"T5\"}");
        JsonNode e = c.receive("error");
        assertThat(e.path("code").asText()).isEqualTo("too_many_subscriptions");
        assertThat(e.path("ref").asText()).isEqualTo("s5");
    }

    @Test
    void sysMetricsQueryReturnsCounters() throws Exception {
        RawClient c = client("c");
        c.send("{\"op\":\"query\",\"type\":\"$SYS/metrics\",\"qid\":\"m\",\"data\":{}}");
        JsonNode r = c.receive("reply");
        assertThat(r.path("from").asText()).isEqualTo("$SYS");
        assertThat(r.path("data").path("clients").asInt()).isEqualTo(1);
        assertThat(r.path("data").has("msgsIn")).isTrue();
        assertThat(r.path("data").has("refusals")).isTrue();
    }

    @Test
    void silentClientIsClosedAfterIdleTimeout() throws Exception {
        broker.close();
        broker = BrokerServer.start(Brokers.config().idleTimeout(Duration.ofMillis(300)).build());
        RawClient c = client("sleepy");
        JsonNode e = c.receive("error");
        assertThat(e.path("code").asText()).isEqualTo("idle_timeout");
        assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
    }
}
