package org.robograph.ide.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.ide.monitor.BrokerRig;
import org.robograph.ide.monitor.OperatorActions;

/** The editor's Run over a real broker and dispatcher, and the palette from the broker's live catalog. */
@Tag("socket")
class RunOnDispatcherTest {
    @TempDir
    Path tmp;

    private final ExecutorService ui = Executors.newSingleThreadExecutor();
    private BrokerRig rig;
    private MainViewModel main;

    @AfterEach
    void tearDown() throws Exception {
        if (main != null) {
            main.monitor().close();
        }
        if (rig != null) {
            rig.close();
        }
        ui.shutdownNow();
    }

    private <T> T await(Callable<T> read, Predicate<T> until, String what) throws Exception {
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

    @Test
    void runSendsTheOpenNetToTheDispatcherAndSwitchesToTheMonitor() throws Exception {
        rig = BrokerRig.open(tmp.resolve("r1.log.xml"));
        rig.module.define("dock_request", Map.of("fields", Map.of("station", "string", "urgent", "boolean"),
                "required", java.util.List.of("station")), false, "ask the base to dock");
        main = RunCommandsTest.goPointOpen(tmp, ui);
        main.monitor().settings().addressProperty().set("127.0.0.1:" + rig.port());
        ui.submit(() -> main.monitor().connectWithSettings()).get(5, TimeUnit.SECONDS).get(10, TimeUnit.SECONDS);

        var dock = await(() -> main.editor().catalog().type("dock_request"), java.util.Optional::isPresent,
                "the live type in the palette").orElseThrow();
        assertThat(dock.fields()).containsOnlyKeys("station", "urgent");
        assertThat(main.editor().catalog().type("set_goal")).isPresent(); // the built-in types stay
        assertThat(await(() -> main.run().statusProperty().get(), s -> s.contains("types live"), "palette status"))
                .contains("broker ide/monitor@127.0.0.1:" + rig.port());

        await(() -> main.monitor().dispatchers(), d -> d.contains("r1/dispatch"), "the dispatcher");
        OperatorActions.Outcome o = ui.submit(() -> main.run().run("r1/dispatch", "x=1, y=2", 0, "parallel"))
                .get(5, TimeUnit.SECONDS).get(15, TimeUnit.SECONDS);
        assertThat(o.ok()).as(o.text()).isTrue();
        assertThat(await(() -> main.modeProperty().get(), m -> m == Mode.MONITOR, "monitor mode")).isEqualTo(Mode.MONITOR);
        assertThat(await(() -> main.monitor().instances(), l -> l.stream().anyMatch(i -> i.net().equals("GO_POINT")),
                "GO_POINT in the monitor")).isNotEmpty();
    }
}
