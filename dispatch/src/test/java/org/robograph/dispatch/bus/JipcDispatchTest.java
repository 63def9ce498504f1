package org.robograph.dispatch.bus;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.cli.DispatchCommand;
import org.robograph.dispatch.log.LogReader;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.client.Publication;
import org.robograph.jipc.client.Reply;
import picocli.CommandLine;

/** {@code ./robograph dispatch} on a real broker over sockets: a module drives GO_POINT through it. */
@Tag("socket")
class JipcDispatchTest {
    @TempDir
    Path tmp;

    private BrokerServer broker;
    private JipcClient module;
    private DispatchCommand command;
    private CompletableFuture<Integer> exit;

    @AfterEach
    void tearDown() throws Exception {
        if (command != null) {
            command.stop();
            exit.get(10, TimeUnit.SECONDS);
        }
        if (module != null) {
            module.close();
        }
        if (broker != null) {
            broker.close();
        }
    }

    private static Message await(BlockingQueue<Message> q, Predicate<Message> p, String what) throws InterruptedException {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (System.nanoTime() < end) {
            Message m = q.poll(50, TimeUnit.MILLISECONDS);
            if (m != null && p.test(m)) {
                return m;
            }
        }
        throw new AssertionError("no " + what);
    }

    @Test
    void dispatcherRunsANetRequestedOverTheBroker() throws Exception {
        broker = BrokerServer.start(BrokerConfig.builder().port(0).build());
        Path log = tmp.resolve("r1.log.xml");
        command = new DispatchCommand();
        CommandLine cli = new CommandLine(command);
        exit = CompletableFuture.supplyAsync(() -> cli.execute("--name", "r1/dispatch", "--broker",
                "127.0.0.1:" + broker.port(), "--log", log.toString(), "--journal", tmp.resolve("j").toString()));
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        while (command.dispatcher() == null && System.nanoTime() < end && !exit.isDone()) {
            TimeUnit.MILLISECONDS.sleep(10);
        }
        assertThat(command.dispatcher()).as("dispatcher started").isNotNull();

        module = JipcClient.builder().address("127.0.0.1", broker.port()).name("r1/nav").build();
        module.connect().get(10, TimeUnit.SECONDS);
        BlockingQueue<Message> seen = new LinkedBlockingQueue<>();
        module.subscribe("*", null, seen::add);
        CompletableFuture<Reply> ready = module.query("Petri_Net_Snapshot", Map.of(), "r1/dispatch", Duration.ofSeconds(10));
        assertThat(ready.get(15, TimeUnit.SECONDS).data()).containsEntry("dispatcher", "r1/dispatch");

        module.publish(Publication.to("r1/dispatch", "Run_Petri_Net",
                Map.of("net", "GO_POINT", "id", "g", "args", Map.of("x", 1, "y", 2))));
        assertThat(await(seen, m -> m.type().equals("Petri_Net_Accepted"), "accepted").data()).containsEntry("id", "g");
        assertThat(await(seen, m -> m.type().equals("set_goal"), "set_goal").data()).containsEntry("x", 1);
        module.publish("navigator_plan", Map.of("ok", true));
        await(seen, m -> m.type().equals("follow_path"), "follow_path");
        Reply snap = module.query("Petri_Net_Snapshot", Map.of(), "r1/dispatch", Duration.ofSeconds(10)).get(15, TimeUnit.SECONDS);
        assertThat(snap.data().get("instances").toString()).contains("marking=[go]");
        module.publish("autonomous_stopped", Map.of("reached", true));
        assertThat(await(seen, m -> m.type().equals("Petri_Net_Status") && "ended".equals(m.data().get("kind")), "status")
                .data()).containsEntry("dispatcher", "r1/dispatch");
        Message end2 = await(seen, m -> m.type().equals("End_Petri_Net"), "End_Petri_Net");
        assertThat(end2.data()).containsEntry("status", "ok").containsEntry("result", "reached");
        assertThat(end2.to()).contains("r1/nav");

        long[] statuses = {0};
        LogReader.Result r = LogReader.read(log, e -> {
            if (e.element().equals("status")) {
                statuses[0]++;
            }
        });
        assertThat(r.damaged()).isFalse();
        assertThat(statuses[0]).isGreaterThanOrEqualTo(4);
    }
}
