package org.robograph.bench.broker;

import io.nats.client.Connection;
import io.nats.client.Dispatcher;
import io.nats.client.Nats;
import io.nats.client.Options;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.function.Consumer;

/** Debian's nats-server on a free loopback port, driven by jnats. */
final class NatsTarget implements BenchTarget {
    private Process process;
    private int port;

    @Override
    public String name() {
        return "nats";
    }

    @Override
    public void start() throws Exception {
        Path bin = Processes.ensureInstalled("nats-server", "nats-server");
        port = Processes.freePort();
        process = Processes.start(List.of(bin.toString(), "-a", "127.0.0.1", "-p", Integer.toString(port)),
                Files.createTempFile("nats-bench", ".log"));
        Processes.awaitPort(port, process, 10_000);
    }

    @Override
    public Conn connect(String id) throws Exception {
        Connection nc = Nats.connect(new Options.Builder().server("nats://127.0.0.1:" + port)
                .connectionName("bench-" + id).build());
        return new Conn() {
            @Override
            public void subscribe(String subject, Consumer<byte[]> handler) {
                Dispatcher d = nc.createDispatcher(m -> handler.accept(m.getData()));
                d.setPendingLimits(-1, -1);
                d.subscribe(subject);
            }

            @Override
            public void publish(String subject, byte[] payload) {
                nc.publish(subject, payload);
            }

            @Override
            public void sync() throws Exception {
                nc.flush(Duration.ofSeconds(10));
            }

            @Override
            public void close() throws Exception {
                nc.close();
            }
        };
    }

    @Override
    public void close() throws Exception {
        Processes.stop(process);
    }
}
