package org.robograph.dispatch.journal;

import static org.assertj.core.api.Assertions.assertThat;
import static org.robograph.dispatch.TestRig.map;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.RequestsTest;
import org.robograph.dispatch.TestRig;
import org.robograph.dispatch.engine.InstanceState;
import org.robograph.nets.library.NetLibrary;

/** Recovery in one JVM: a second dispatcher picks up what the first journalled. */
class JournalTest {
    @TempDir
    Path dir;

    @Test
    void runningInstanceResumesReRunningEntryActionsWithItsTimerRemaining() {
        TestRig first = new TestRig(NetLibrary.builtIn().find("GO_POINT").orElseThrow());
        first.dispatcher.addListener(new Journal(dir));
        first.run("GO_POINT", "g", "x", 1, "y", 2, "timeout", 100).send("navigator_plan", "ok", true);
        first.advance(30).send("unrelated");

        TestRig second = new TestRig(NetLibrary.builtIn().find("GO_POINT").orElseThrow());
        Journal journal = new Journal(dir);
        second.dispatcher.addListener(journal);
        assertThat(journal.restoreInto(second.dispatcher)).isEqualTo(1);
        assertThat(second.types()).containsExactly("follow_path");
        assertThat(second.instance("g").orElseThrow().markedPlaces()).containsExactly("go");
        assertThat(second.history()).startsWith("resumed:g");
        assertThat(second.dispatcher.seq()).isGreaterThan(first.dispatcher.seq());
        second.advance(99.9);
        assertThat(second.instance("g")).isPresent();
        second.advance(0.1);
        assertThat(second.end("g")).containsEntry("result", "timeout");
    }

    @Test
    void serialQueueComesBackSuspendedAndQueuedTasksWaitTheirTurn() {
        TestRig first = new TestRig(RequestsTest.workNet());
        first.dispatcher.addListener(new Journal(dir));
        first.request(map("net", "WORK", "id", "low", "mode", "serial", "priority", 0, "args", map("tag", "low")))
                .request(map("net", "WORK", "id", "high", "mode", "serial", "priority", 5, "args", map("tag", "high")))
                .request(map("net", "WORK", "id", "q", "mode", "serial", "priority", 0, "args", map("tag", "q")));

        TestRig second = new TestRig(RequestsTest.workNet());
        new Journal(dir).restoreInto(second.dispatcher);
        assertThat(second.instance("low").orElseThrow().state()).isEqualTo(InstanceState.SUSPENDED);
        assertThat(second.instance("q").orElseThrow().state()).isEqualTo(InstanceState.QUEUED);
        assertThat(second.ofType("working").stream().map(m -> m.data().get("tag"))).containsExactly("high");
        second.send("done", "tag", "high");
        assertThat(second.ofType("working").stream().map(m -> m.data().get("tag"))).containsExactly("high", "low");
        second.send("done", "tag", "low");
        assertThat(second.ofType("working").stream().map(m -> m.data().get("tag"))).containsExactly("high", "low", "q");
    }
}
