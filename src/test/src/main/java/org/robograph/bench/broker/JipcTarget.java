package org.robograph.bench.broker;

import org.robograph.jipc.client.JipcClient;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/** The JIPC broker in its own JVM (as deployed), driven by {@link JipcClient}. */
final class JipcTarget implements BenchTarget {
    private Process process;
    private int port;

    @Override
    public String name() {
        return "jipc";
    }

    @Override
    public void start() throws Exception {
        port = Processes.freePort();
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Path log = Files.createTempFile("jipc-bench-broker", ".log");
        process = Processes.start(List.of(java, "-Xms512m", "-Xmx2g", "-Djipc.log.level=WARN",
                "-cp", System.getProperty("java.class.path"), "org.robograph.jipc.broker.cli.BrokerCli",
                "--port", Integer.toString(port), "--bind", "127.0.0.1", "--max-outbound", Long.toString(512L << 20)),
                log);
        Processes.awaitPort(port, process, 20_000);
    }

    @Override
    public Conn connect(String id) throws Exception {
        JipcClient c = JipcClient.builder().address("127.0.0.1", port).name("bench/" + id).build();
        c.connect().get(10, TimeUnit.SECONDS);
        return new Conn() {
            @Override
            public void subscribe(String subject, Consumer<byte[]> handler) {
                c.subscribe(subject, m -> handler.accept(m.rawData().getBytes(StandardCharsets.UTF_8)));
            }

            @Override
            public void publish(String subject, byte[] payload) {
                c.publishJson(subject, null, new String(payload, StandardCharsets.UTF_8));
            }

            @Override
            public void sync() throws Exception {
                c.publishAcked("bench.sync", Map.of()).get(10, TimeUnit.SECONDS);
            }

            @Override
            public void close() {
                c.close();
            }
        };
    }

    @Override
    public void close() throws Exception {
        Processes.stop(process);
    }
}
