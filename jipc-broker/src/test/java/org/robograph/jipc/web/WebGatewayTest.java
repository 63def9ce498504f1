package org.robograph.jipc.web;

import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.broker.acl.AclPolicy;
import org.robograph.jipc.broker.acl.TokenHasher;
import org.robograph.jipc.testutil.Brokers;
import org.robograph.jipc.testutil.RawClient;

import java.io.ByteArrayInputStream;
import java.net.URI;
import java.net.http.HttpClient;
import java.net.http.HttpRequest;
import java.net.http.HttpResponse;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutionException;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The gateway over real sockets: files and headers, the Origin check, and the TCP side's bad-input cases. */
@Tag("socket")
class WebGatewayTest {
    static final String VIEWER = "viewer-secret";
    static final String OPERATOR = "operator-secret";

    private BrokerServer broker;
    private WebGateway web;
    private final HttpClient http = HttpClient.newHttpClient();

    @BeforeEach
    void start(@org.junit.jupiter.api.io.TempDir Path dir) throws Exception {
        String acl = "users:\n"
                + "  - {user: viewer, name: \"web/*\", token: \"" + TokenHasher.hash(VIEWER, 1000) + "\", roles: [viewer]}\n"
                + "  - {user: operator, name: \"ops/*\", token: \"" + TokenHasher.hash(OPERATOR, 1000)
                + "\", roles: [viewer, operator]}\n"
                + "roles:\n"
                + "  viewer:\n"
                + "    subscribe: [{type: Petri_Net_Status}, {type: Tick}]\n"
                + "  operator:\n"
                + "    publish: [{type: Run_Petri_Net}, {type: Tick}]\n"
                + "    subscribe: [{type: \"*\"}]\n";
        Files.writeString(dir.resolve("world.yaml"), "name: tiny\nsize: [4, 3]\nwalls:\n  - rect: [[0, 0], [4, 3]]\n");
        Files.createDirectories(dir.resolve("nets"));
        Files.writeString(dir.resolve("nets/TINY.net.xml"), "<net name=\"TINY\"/>");
        broker = BrokerServer.start(Brokers.config().maxFrame(4096)
                .acl(AclPolicy.load(new ByteArrayInputStream(acl.getBytes(StandardCharsets.UTF_8)), "test acl")).build());
        web = WebGateway.start(broker, WebConfig.of(0).withWorld(dir.resolve("world.yaml")).withNets(dir.resolve("nets"))
                .withOrigins(List.of("https://ops.example.org")));
    }

    @AfterEach
    void stop() {
        web.close();
        broker.close();
    }

    private HttpResponse<String> get(String path) throws Exception {
        return http.send(HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + web.port() + path)).build(),
                HttpResponse.BodyHandlers.ofString());
    }

    @Test
    void pageIsServedWithSecurityHeaders() throws Exception {
        HttpResponse<String> r = get("/");
        assertThat(r.statusCode()).isEqualTo(200);
        assertThat(r.body()).contains("RoboGraph monitor");
        assertThat(r.headers().firstValue("content-security-policy").orElseThrow())
                .contains("frame-ancestors 'none'").contains("script-src 'self'");
        assertThat(r.headers().firstValue("x-content-type-options")).contains("nosniff");
        assertThat(r.headers().firstValue("referrer-policy")).contains("no-referrer");
        assertThat(get("/app.js").headers().firstValue("content-type").orElseThrow()).startsWith("text/javascript");
    }

    @Test
    void worldIsServedAsJsonAndNetsByName() throws Exception {
        assertThat(get("/world.json").body()).contains("\"size\":[4,3]");
        assertThat(get("/nets/TINY.net.xml").body()).contains("TINY");
        assertThat(get("/nets/").body()).isEqualTo("[\"TINY\"]");
    }

    @ParameterizedTest
    @CsvSource({"/../pom.xml", "/nets/..%2Fworld.yaml.net.xml", "/org/robograph/jipc/web/static/app.js",
            "/nets/NOPE.net.xml", "/ws2"})
    void pathsOutsideTheServedFilesAreNotFound(String path) throws Exception {
        assertThat(get(path).statusCode()).isEqualTo(404);
    }

    @Test
    void postIsRefused() throws Exception {
        HttpResponse<String> r = http.send(HttpRequest.newBuilder(URI.create("http://127.0.0.1:" + web.port() + "/"))
                .POST(HttpRequest.BodyPublishers.ofString("x")).build(), HttpResponse.BodyHandlers.ofString());
        assertThat(r.statusCode()).isEqualTo(405);
    }

    @Test
    void welcomeNamesUserAndRoles() throws Exception {
        try (WsClient c = WsClient.hello(web.port(), "ops/alice", OPERATOR)) {
            JsonNode w = c.receive("welcome");
            assertThat(w.path("name").asText()).isEqualTo("ops/alice");
            assertThat(w.path("user").asText()).isEqualTo("operator");
            assertThat(w.path("roles").toString()).isEqualTo("[\"viewer\",\"operator\"]");
            assertThat(w.path("maxFrame").asInt()).isEqualTo(4096);
        }
    }

    @Test
    void wrongTokenIsUnauthorizedAndClosed() throws Exception {
        try (WsClient c = WsClient.hello(web.port(), "web/eve", "guess")) {
            assertThat(c.receive("error").path("code").asText()).isEqualTo("unauthorized");
            c.awaitClose();
        }
    }

    @Test
    void foreignOriginIsRefusedAndAllowListedOriginAccepted() throws Exception {
        assertThatThrownBy(() -> WsClient.open(web.port(), "http://evil.example.com"))
                .isInstanceOf(ExecutionException.class);
        try (WsClient c = WsClient.open(web.port(), "https://ops.example.org")) {
            c.send("{\"op\":\"hello\",\"v\":1,\"name\":\"web/a\",\"token\":\"" + VIEWER + "\"}");
            assertThat(c.receive("welcome").path("user").asText()).isEqualTo("viewer");
        }
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
            "invalid JSON|{\"op\":|bad_frame",
            "not an object|[1,2,3]|bad_frame",
            "unknown op|{\"op\":\"explode\"}|unknown_op",
            "missing op|{\"type\":\"T\"}|missing_field",
            "missing data|{\"op\":\"pub\",\"type\":\"T\"}|missing_field"})
    void badFramesAreAnsweredAndTheConnectionStaysUsable(String what, String frame, String code) throws Exception {
        try (WsClient c = WsClient.hello(web.port(), "ops/bad", OPERATOR)) {
            c.receive("welcome");
            c.send(frame);
            assertThat(c.receive("error").path("code").asText()).as(what).isEqualTo(code);
            c.send("{\"op\":\"ping\",\"t\":7}");
            assertThat(c.receive("pong").path("t").asInt()).isEqualTo(7);
        }
    }

    @Test
    void binaryFrameIsABadFrame() throws Exception {
        try (WsClient c = WsClient.hello(web.port(), "ops/bin", OPERATOR)) {
            c.receive("welcome");
            c.sendBinary("{\"op\":\"ping\",\"t\":1}".getBytes(StandardCharsets.UTF_8));
            assertThat(c.receive("error").path("code").asText()).isEqualTo("bad_frame");
        }
    }

    @Test
    void frameAboveMaxFrameClosesTheConnection() throws Exception {
        try (WsClient c = WsClient.hello(web.port(), "ops/big", OPERATOR)) {
            c.receive("welcome");
            c.send("{\"op\":\"pub\",\"type\":\"T\",\"data\":{\"s\":\"" + "x".repeat(10_000) + "\"}}");
            assertThat(c.awaitClose()).isIn(1009, -1);
        }
    }

    @Test
    void tooManyBadFramesCloseTheConnection() throws Exception {
        try (WsClient c = WsClient.hello(web.port(), "ops/garbage", OPERATOR)) {
            c.receive("welcome");
            for (int i = 0; i < 10; i++) {
                c.send("nonsense");
            }
            assertThat(c.receive("error").path("code").asText()).isEqualTo("bad_frame");
            c.awaitClose();
        }
    }

    @Test
    void firstFrameMustBeHello() throws Exception {
        try (WsClient c = WsClient.open(web.port(), null)) {
            c.send("{\"op\":\"ping\",\"t\":1}");
            assertThat(c.receive("error").path("code").asText()).isIn("hello_required", "unauthorized");
            c.awaitClose();
        }
    }

    @Test
    void viewerIsForbiddenToStartATask() throws Exception {
        try (WsClient c = WsClient.hello(web.port(), "web/v", VIEWER)) {
            c.receive("welcome");
            c.send("{\"op\":\"pub\",\"type\":\"Run_Petri_Net\",\"to\":\"r1/dispatch\",\"mid\":\"m1\",\"ack\":true,"
                    + "\"data\":{\"net\":\"GO_POINT\"}}");
            JsonNode e = c.receive("error");
            assertThat(e.path("code").asText()).isEqualTo("forbidden");
            assertThat(e.path("ref").asText()).isEqualTo("m1");
        }
    }

    @Test
    void messagesCrossBetweenWebSocketAndTcp() throws Exception {
        try (WsClient viewer = WsClient.hello(web.port(), "web/v", VIEWER);
             WsClient operator = WsClient.hello(web.port(), "ops/o", OPERATOR)) {
            viewer.receive("welcome");
            operator.receive("welcome");
            viewer.send("{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"Tick\"}");
            viewer.send("{\"op\":\"ping\",\"t\":1}");
            viewer.receive("pong");
            operator.send("{\"op\":\"pub\",\"type\":\"Tick\",\"data\":{\"n\":42}}");
            JsonNode m = viewer.receive("msg");
            assertThat(m.path("from").asText()).isEqualTo("ops/o");
            assertThat(m.path("data").path("n").asInt()).isEqualTo(42);
        }
    }
}
