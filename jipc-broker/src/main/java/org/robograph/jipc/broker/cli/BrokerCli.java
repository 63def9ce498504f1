package org.robograph.jipc.broker.cli;

import io.netty.handler.ssl.ClientAuth;
import io.netty.handler.ssl.SslContext;
import io.netty.handler.ssl.SslContextBuilder;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.broker.acl.AclException;
import org.robograph.jipc.broker.acl.AclPolicy;
import org.robograph.jipc.broker.acl.TokenHasher;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.protocol.Json;
import org.robograph.jipc.web.WebConfig;
import org.robograph.jipc.web.WebGateway;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.File;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.security.SecureRandom;
import java.time.Duration;
import java.util.Base64;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/** {@code ./robograph broker}: runs the JIPC broker until interrupted. */
@Command(name = "broker", mixinStandardHelpOptions = true, sortOptions = false,
        description = "Run the JIPC broker (length-prefixed JSON over TCP, optional TLS and ACL).",
        subcommands = {BrokerCli.HashToken.class, BrokerCli.Metrics.class})
public final class BrokerCli implements java.util.concurrent.Callable<Integer> {
    @Option(names = "--port", description = "TCP port (default ${DEFAULT-VALUE}).")
    int port = BrokerConfig.DEFAULT_PORT;

    @Option(names = "--bind", description = "Address to listen on (default ${DEFAULT-VALUE}).")
    String bind = "127.0.0.1";

    @Option(names = "--acl", paramLabel = "FILE", description = "YAML users and roles; deny by default once given.")
    File acl;

    @Option(names = "--tls-cert", paramLabel = "F", description = "Server certificate chain (PEM).")
    File tlsCert;

    @Option(names = "--tls-key", paramLabel = "F", description = "Server private key (PKCS#8 PEM).")
    File tlsKey;

    @Option(names = "--tls-client-ca", paramLabel = "F", description = "Require client certificates signed by this CA (PEM).")
    File tlsClientCa;

    @Option(names = "--max-frame", paramLabel = "BYTES", description = "Largest frame accepted (default ${DEFAULT-VALUE}).")
    int maxFrame = 1 << 20;

    @Option(names = "--max-outbound", paramLabel = "BYTES",
            description = "Bytes queued for one consumer before it is disconnected as slow (default ${DEFAULT-VALUE}).")
    long maxOutbound = 64L << 20;

    @Option(names = "--idle-timeout", paramLabel = "SECONDS", description = "Close silent clients after (default ${DEFAULT-VALUE}).")
    int idleSeconds = 60;

    @Option(names = "--io-threads", description = "Netty I/O threads (default: half the cores, at least 1).")
    int ioThreads;

    @Option(names = "--insecure", description = "Allow the open broker (no ACL) on a non-loopback address.")
    boolean insecure;

    @Option(names = "--http-port", paramLabel = "PORT",
            description = "Also serve the web monitor and JIPC over WebSocket (/ws) on this HTTP port.")
    Integer httpPort;

    @Option(names = "--http-origin", paramLabel = "ORIGIN",
            description = "Another origin (e.g. https://ops.example.org) whose pages may open /ws; repeatable.")
    java.util.List<String> httpOrigins = new java.util.ArrayList<>();

    @Option(names = "--world", paramLabel = "FILE", description = "World map (YAML) the web monitor draws.")
    File world;

    @Option(names = "--nets", paramLabel = "DIR", description = "Folder of NAME.net.xml the web monitor draws and offers.")
    File nets;

    @Override
    public Integer call() throws Exception {
        BrokerConfig.Builder b = BrokerConfig.builder().port(port).bind(bind).maxFrame(maxFrame).insecure(insecure)
                .idleTimeout(Duration.ofSeconds(idleSeconds)).ioThreads(ioThreads)
                .outboundLimits((int) Math.min(1 << 20, maxOutbound / 4), (int) Math.min(4 << 20, maxOutbound / 2),
                        maxOutbound);
        if (acl != null) {
            try {
                b.acl(AclPolicy.load(acl.toPath()));
            } catch (AclException e) {
                System.err.println("broker: " + e.getMessage());
                return 2;
            }
        }
        if (tlsCert != null || tlsKey != null) {
            if (tlsCert == null || tlsKey == null) {
                System.err.println("broker: --tls-cert and --tls-key go together");
                return 2;
            }
            SslContextBuilder ssl = SslContextBuilder.forServer(tlsCert, tlsKey);
            if (tlsClientCa != null) {
                ssl.trustManager(tlsClientCa).clientAuth(ClientAuth.REQUIRE);
            }
            SslContext ctx = ssl.build();
            b.tls(ctx);
        }
        BrokerServer server;
        try {
            server = BrokerServer.start(b.build());
        } catch (IllegalArgumentException e) {
            System.err.println("broker: " + e.getMessage());
            return 2;
        }
        WebGateway web = null;
        if (httpPort != null) {
            WebConfig wc = WebConfig.of(httpPort).withOrigins(httpOrigins);
            if (world != null) {
                wc = wc.withWorld(world.toPath());
            }
            if (nets != null) {
                wc = wc.withNets(nets.toPath());
            }
            try {
                web = WebGateway.start(server, wc);
            } catch (java.io.IOException | RuntimeException e) {
                server.close();
                System.err.println("broker: web gateway: " + e.getMessage());
                return 2;
            }
        }
        WebGateway gateway = web;
        CountDownLatch stopped = new CountDownLatch(1);
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            if (gateway != null) {
                gateway.close();
            }
            server.close();
            stopped.countDown();
        }, "jipc-shutdown"));
        System.out.println("jipc broker listening on " + bind + ":" + server.port());
        if (gateway != null) {
            System.out.println("web monitor on http://" + bind + ":" + gateway.port() + "/");
        }
        System.out.flush();
        stopped.await();
        return 0;
    }

    /** {@code broker hash-token}: prints a salted hash for the ACL file, and a fresh token if none is given. */
    @Command(name = "hash-token", mixinStandardHelpOptions = true,
            description = "Print the salted hash of a token for the ACL file (reads the token from stdin if not given).")
    static final class HashToken implements java.util.concurrent.Callable<Integer> {
        @CommandLine.Parameters(arity = "0..1", paramLabel = "TOKEN", description = "The token; '-' or absent reads stdin, --generate makes one.")
        String token;

        @Option(names = "--generate", description = "Generate a random token and print it with its hash.")
        boolean generate;

        @Option(names = "--iterations", description = "PBKDF2 iterations (default ${DEFAULT-VALUE}).")
        int iterations = TokenHasher.DEFAULT_ITERATIONS;

        @Override
        public Integer call() throws Exception {
            PrintWriter out = new PrintWriter(System.out, true, StandardCharsets.UTF_8);
            if (generate) {
                byte[] b = new byte[24];
                new SecureRandom().nextBytes(b);
                token = Base64.getUrlEncoder().withoutPadding().encodeToString(b);
                out.println("token: " + token);
            } else if (token == null || "-".equals(token)) {
                token = new String(System.in.readAllBytes(), StandardCharsets.UTF_8).strip();
            }
            if (token.isEmpty()) {
                System.err.println("hash-token: empty token");
                return 2;
            }
            out.println((generate ? "hash: " : "") + TokenHasher.hash(token, iterations));
            return 0;
        }
    }

    /** {@code broker metrics}: connects as a client and prints the broker's metrics snapshot as JSON. */
    @Command(name = "metrics", mixinStandardHelpOptions = true, description = "Print a running broker's metrics (JSON).")
    static final class Metrics implements java.util.concurrent.Callable<Integer> {
        @Option(names = "--host", description = "Broker host (default ${DEFAULT-VALUE}).")
        String host = "127.0.0.1";

        @Option(names = "--port", description = "Broker port (default ${DEFAULT-VALUE}).")
        int port = BrokerConfig.DEFAULT_PORT;

        @Option(names = "--name", description = "Client name to connect as (default ${DEFAULT-VALUE}).")
        String name = "cli/metrics";

        @Option(names = "--token", description = "Token, when the broker has an ACL.")
        String token;

        @Option(names = "--tls-ca", paramLabel = "F", description = "Connect with TLS trusting this CA (PEM).")
        File tlsCa;

        @Override
        public Integer call() throws Exception {
            JipcClient.Builder b = JipcClient.builder().address(host, port).name(name).token(token)
                    .handlerExecutor(Runnable::run);
            if (tlsCa != null) {
                b.tls(tlsCa);
            }
            try (JipcClient c = b.build()) {
                c.connect().get(5, TimeUnit.SECONDS);
                Map<String, Object> m = c.brokerMetrics(Duration.ofSeconds(5)).get(6, TimeUnit.SECONDS);
                System.out.println(Json.MAPPER.writerWithDefaultPrettyPrinter().writeValueAsString(m));
                return 0;
            } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
                System.err.println("metrics: " + (e.getCause() != null ? e.getCause().getMessage() : e.toString()));
                return 1;
            }
        }
    }

    public static void main(String[] args) {
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("logback.configurationFile", "jipc-broker-logback.xml");
        }
        if (System.getProperty("io.netty.leakDetection.level") == null) {
            io.netty.util.ResourceLeakDetector.setLevel(io.netty.util.ResourceLeakDetector.Level.DISABLED);
        }
        System.exit(new CommandLine(new BrokerCli()).execute(args));
    }
}
