package org.robograph.jipc.broker.acl;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.testutil.Brokers;
import org.robograph.jipc.testutil.RawClient;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;

/** The ACL enforced by a running broker. */
class AclBrokerTest {
    private BrokerServer broker;
    private final List<RawClient> clients = new ArrayList<>();

    @BeforeEach
    void start() throws Exception {
        broker = BrokerServer.start(Brokers.config().acl(ExamplePolicies.load()).build());
    }

    @AfterEach
    void stop() throws Exception {
        for (RawClient c : clients) {
            c.close();
        }
        broker.close();
    }

    private RawClient connect(String name, String token) throws Exception {
        RawClient c = new RawClient(broker.port());
        clients.add(c);
        c.send("{\"op\":\"hello\",\"v\":1,\"name\":\"" + name + "\",\"token\":\"" + token + "\"}");
        return c;
    }

    private RawClient client(String name, String token) throws Exception {
        RawClient c = connect(name, token);
        assertThat(c.receive().path("op").asText()).isEqualTo("welcome");
        return c;
    }

    @Test
    void wrongTokenIsUnauthorizedAndClosed() throws Exception {
        RawClient c = connect("r1/nav", "guess");
        JsonNode e = c.receive();
        assertThat(e.path("code").asText()).isEqualTo("unauthorized");
        assertThat(c.closedByBroker(Duration.ofSeconds(5))).isTrue();
        assertThat(broker.metrics().snapshot().get("unauthorized")).isEqualTo(1L);
    }

    @Test
    void forbiddenPublishIsAnsweredCountedAndConnectionStaysOpen() throws Exception {
        RawClient viewer = client("web/viewer", ExamplePolicies.VIEWER);
        viewer.send("{\"op\":\"pub\",\"type\":\"Run_Petri_Net\",\"to\":\"r1/dispatch\",\"mid\":\"x1\",\"data\":{}}");
        JsonNode e = viewer.receive("error");
        assertThat(e.path("code").asText()).isEqualTo("forbidden");
        assertThat(e.path("message").asText()).contains("pub").contains("Run_Petri_Net");
        assertThat(e.path("ref").asText()).isEqualTo("x1");
        viewer.send("{\"op\":\"sub\",\"sid\":\"s9\",\"type\":\"Run_Petri_Net\"}");
        JsonNode e2 = viewer.receive("error");
        assertThat(e2.path("code").asText()).isEqualTo("forbidden");
        assertThat(e2.path("ref").asText()).isEqualTo("s9");
        viewer.barrier();
        assertThat(broker.metrics().refusals()).isEqualTo(2);
    }

    @Test
    void dispatcherCommandsReachOnlyDispatchers() throws Exception {
        RawClient r1 = client("r1/dispatch", ExamplePolicies.R1);
        RawClient fleet = client("fleet/dispatch", ExamplePolicies.FLEET);
        r1.send("{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"*\"}");
        r1.barrier();
        fleet.send("{\"op\":\"pub\",\"type\":\"Run_Petri_Net\",\"to\":\"r1/nav\",\"data\":{}}");
        assertThat(fleet.receive("error").path("code").asText()).isEqualTo("forbidden");
        fleet.send("{\"op\":\"pub\",\"type\":\"Run_Petri_Net\",\"to\":\"r1/dispatch\",\"mid\":\"m\",\"ack\":true,"
                + "\"data\":{\"net\":\"patrol\"}}");
        assertThat(fleet.receive("ack").path("delivered").asInt()).isEqualTo(1);
        JsonNode m = r1.receive("msg");
        assertThat(m.path("from").asText()).isEqualTo("fleet/dispatch");
        assertThat(m.path("data").path("net").asText()).isEqualTo("patrol");
    }

    @Test
    void robotSeesOnlyItsOwnRobotsUnaddressedTraffic() throws Exception {
        RawClient dispatch = client("r1/dispatch", ExamplePolicies.R1);
        RawClient r1nav = client("r1/nav", ExamplePolicies.R1);
        RawClient r2nav = client("r2/nav", ExamplePolicies.R2);
        dispatch.send("{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"Done\"}");
        dispatch.barrier();
        r2nav.send("{\"op\":\"pub\",\"type\":\"Done\",\"data\":{\"who\":\"r2\"}}");
        r2nav.barrier();
        r1nav.send("{\"op\":\"pub\",\"type\":\"Done\",\"data\":{\"who\":\"r1\"}}");
        assertThat(dispatch.receive("msg").path("data").path("who").asText()).isEqualTo("r1");
        r2nav.send("{\"op\":\"pub\",\"type\":\"Done\",\"to\":\"r1/dispatch\",\"data\":{\"who\":\"r2-addressed\"}}");
        assertThat(dispatch.receive("msg").path("data").path("who").asText()).isEqualTo("r2-addressed");
    }

    @Test
    void viewerGetsOnlyItsThreeTypes() throws Exception {
        RawClient viewer = client("web/viewer", ExamplePolicies.VIEWER);
        RawClient nav = client("r1/nav", ExamplePolicies.R1);
        viewer.send("{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"*\"}");
        viewer.barrier();
        nav.send("{\"op\":\"pub\",\"type\":\"secret_map\",\"data\":{}}");
        nav.send("{\"op\":\"pub\",\"type\":\"robot_pose\",\"data\":{}}");
        assertThat(viewer.receive("msg").path("type").asText()).isEqualTo("robot_pose");
    }
}
