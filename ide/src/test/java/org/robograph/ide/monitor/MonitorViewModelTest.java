package org.robograph.ide.monitor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.cli.DispatchCommand;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Publication;
import org.robograph.nets.model.PetriNet;
import picocli.CommandLine;

/** The monitor over a real broker and a real dispatcher ({@code ./robograph dispatch}) running GO_POINT. */
@Tag("socket")
class MonitorViewModelTest {
    @TempDir
    Path tmp;

    private BrokerServer broker;
    private DispatchCommand command;
    private CompletableFuture<Integer> exit;
    private JipcClient module;
    private final ExecutorService ui = Executors.newSingleThreadExecutor();
    private MonitorViewModel early;
    private MonitorViewModel late;

    @AfterEach
    void tearDown() throws Exception {
        for (AutoCloseable c : new AutoCloseable[] {early, late, module}) {
            if (c != null) {
                c.close();
            }
        }
        if (command != null) {
            command.stop();
            exit.get(10, TimeUnit.SECONDS);
        }
        if (broker != null) {
            broker.close();
        }
        ui.shutdownNow();
    }

    /** Reads the view model on its own executor, as the view does on the FX thread, until it holds. */
    private <T> T await(Callable<T> read, java.util.function.Predicate<T> until, String what) throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(20);
        T last = null;
        while (System.nanoTime() < end) {
            last = ui.submit(read).get(5, TimeUnit.SECONDS);
            if (until.test(last)) {
                return last;
            }
            TimeUnit.MILLISECONDS.sleep(20);
        }
        throw new AssertionError("no " + what + "; last: " + last);
    }

    /** Until the dispatcher answers its snapshot query (it subscribes a moment after connecting). */
    private void awaitDispatcherServing() throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (true) {
            try {
                module.query("Petri_Net_Snapshot", Map.of(), "r1/dispatch", Duration.ofSeconds(5)).get(10, TimeUnit.SECONDS);
                return;
            } catch (java.util.concurrent.ExecutionException e) {
                if (System.nanoTime() > end || exit.isDone()) {
                    throw e;
                }
                TimeUnit.MILLISECONDS.sleep(50);
            }
        }
    }

    private Optional<MonitoredInstance> g(MonitorViewModel vm) {
        return vm.instance("r1/dispatch", "g");
    }

    @Test
    void followsGoPointLiveAndALateMonitorSeesTheSnapshotState() throws Exception {
        broker = BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build());
        command = new DispatchCommand();
        CommandLine cli = new CommandLine(command);
        exit = CompletableFuture.supplyAsync(() -> cli.execute("--name", "r1/dispatch", "--broker",
                "127.0.0.1:" + broker.port(), "--log", tmp.resolve("r1.log.xml").toString()));
        module = JipcClient.builder().address("127.0.0.1", broker.port()).name("r1/nav").build();
        module.connect().get(10, TimeUnit.SECONDS);
        awaitDispatcherServing();

        early = new MonitorViewModel(ui);
        early.connect("127.0.0.1", broker.port(), "ide/monitor", Optional.empty()).get(10, TimeUnit.SECONDS);
        await(early::dispatchers, d -> d.contains("r1/dispatch"), "dispatcher found from the catalog");

        module.publish(Publication.to("r1/dispatch", "Run_Petri_Net",
                Map.of("net", "GO_POINT", "id", "g", "owner", "r1/nav", "args", Map.of("x", 1, "y", 2))));
        MonitoredInstance started = await(() -> g(early), i -> i.map(x -> x.marking().contains("set_goal")).orElse(false),
                "g started").orElseThrow();
        assertThat(started.net()).isEqualTo("GO_POINT");
        PetriNet net = await(() -> early.net(started.hash().isEmpty() ? g(early).orElseThrow().hash() : started.hash()),
                Optional::isPresent, "GO_POINT definition").orElseThrow();
        assertThat(net.name()).isEqualTo("GO_POINT");

        module.publish("navigator_plan", Map.of("ok", true));
        MonitoredInstance going = await(() -> g(early), i -> i.map(x -> x.marking().equals(java.util.List.of("go")))
                .orElse(false), "g in go").orElseThrow();
        assertThat(going.lastFired()).contains("path");
        assertThat(going.state()).isEqualTo("running");
        String whyPath = await(() -> early.whyNotFiring(g(early).orElseThrow(), "path"), w -> !w.contains("not arrived"),
                "why for path");
        assertThat(whyPath).contains("Input places without a mark: set_goal").contains("Waits for a message navigator_plan")
                .contains("last seen").contains("Guard: msg.ok");
        assertThat(early.whyNotFiring(going, "stop")).contains("Enabled by the marking")
                .contains("Waits for a message autonomous_stopped; not seen since the monitor connected");

        late = new MonitorViewModel(ui);
        late.connect("127.0.0.1", broker.port(), "ide/late", Optional.empty()).get(10, TimeUnit.SECONDS);
        MonitoredInstance seenLate = await(() -> g(late), Optional::isPresent, "g from the snapshot").orElseThrow();
        assertThat(seenLate.marking()).containsExactly("go");
        assertThat(seenLate.owner()).isEqualTo("r1/nav");
        assertThat(await(() -> late.net(seenLate.hash()), Optional::isPresent, "definition for the late monitor")).isPresent();
        assertThat(await(late::queues, q -> q.containsKey("r1/dispatch"), "queue of r1/dispatch")).containsKey("r1/dispatch");

        module.publish("autonomous_stopped", Map.of("reached", true));
        assertThat(await(() -> g(late), i -> i.map(x -> x.state().startsWith("ended")).orElse(false), "g ended")
                .orElseThrow().state()).isEqualTo("ended:ok");
    }
}
