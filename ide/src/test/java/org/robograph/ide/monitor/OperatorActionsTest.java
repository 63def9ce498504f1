package org.robograph.ide.monitor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.jipc.client.Publication;

/** Starting and cancelling tasks from the monitor over a real broker with an ACL and a real dispatcher. */
@Tag("socket")
class OperatorActionsTest {
    @TempDir
    Path tmp;

    private final ExecutorService ui = Executors.newSingleThreadExecutor();
    private BrokerRig rig;

    @AfterEach
    void tearDown() throws Exception {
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

    private OperatorActions.Outcome onUi(Callable<java.util.concurrent.CompletableFuture<OperatorActions.Outcome>> action)
            throws Exception {
        return ui.submit(action).get(5, TimeUnit.SECONDS).get(15, TimeUnit.SECONDS);
    }

    @Test
    void anOperatorStartsATaskWithParametersAndCancelsIt() throws Exception {
        rig = BrokerRig.secured(tmp.resolve("r1.log.xml"));
        MonitorViewModel vm = rig.monitor(ui, "ide/ops", Optional.of(BrokerRig.OPERATOR));
        await(vm::dispatchers, d -> d.contains("r1/dispatch"), "the dispatcher");

        OperatorActions.Outcome started = onUi(() -> vm.startTask("r1/dispatch", "GO_POINT", "op1", "x=1, y=2.5", 0,
                "parallel"));
        assertThat(started.ok()).as(started.text()).isTrue();
        assertThat(started.text()).contains("Accepted by r1/dispatch: 'op1'");
        MonitoredInstance op1 = await(() -> vm.instance("r1/dispatch", "op1"), i -> i.map(x -> x.owner().equals("ide/ops"))
                .orElse(false), "op1 with its owner from the snapshot").orElseThrow();
        assertThat(op1.params()).containsEntry("x", 1).containsEntry("y", 2.5);

        OperatorActions.Outcome cancelled = onUi(() -> vm.cancelTask(op1, Optional.empty()));
        assertThat(cancelled.ok()).as(cancelled.text()).isTrue();
        assertThat(cancelled.text()).contains("'op1' ended: cancelled");
        assertThat(await(() -> vm.actionResultProperty().get(), t -> t.contains("cancelled"), "result shown")).contains("op1");
    }

    @Test
    void theDispatchersRefusalIsShownWithItsReason() throws Exception {
        rig = BrokerRig.secured(tmp.resolve("r1.log.xml"));
        MonitorViewModel vm = rig.monitor(ui, "ide/ops", Optional.of(BrokerRig.OPERATOR));
        OperatorActions.Outcome unknown = onUi(() -> vm.startTask("r1/dispatch", "NO_SUCH_NET", "", "", 0, "parallel"));
        assertThat(unknown.ok()).isFalse();
        assertThat(unknown.text()).startsWith("Rejected by r1/dispatch: ").contains("NO_SUCH_NET");

        rig.module.publish(Publication.to("r1/dispatch", "Run_Petri_Net",
                Map.of("net", "GO_POINT", "id", "nav1", "args", Map.of("x", 1, "y", 2))));
        MonitoredInstance nav1 = await(() -> vm.instance("r1/dispatch", "nav1"), Optional::isPresent, "nav1").orElseThrow();
        OperatorActions.Outcome notOwner = onUi(() -> vm.cancelTask(nav1, Optional.empty()));
        assertThat(notOwner.ok()).isFalse();
        assertThat(notOwner.text()).contains("Rejected by r1/dispatch: 'ide/ops' is not the owner of 'nav1'");
        OperatorActions.Outcome outranked = onUi(() -> vm.cancelTask(nav1, Optional.of(5)));
        assertThat(outranked.text()).contains("'nav1' ended: cancelled");
    }

    @Test
    void anActionTheAclForbidsShowsTheBrokersReason() throws Exception {
        rig = BrokerRig.secured(tmp.resolve("r1.log.xml"));
        MonitorViewModel vm = rig.monitor(ui, "ide/view", Optional.of(BrokerRig.VIEWER));
        OperatorActions.Outcome refused = onUi(() -> vm.startTask("r1/dispatch", "GO_POINT", "v1", "x=1,y=2", 0, "parallel"));
        assertThat(refused.ok()).isFalse();
        assertThat(refused.text()).contains("refused by the broker: forbidden");
    }
}
