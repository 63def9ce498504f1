package org.robograph.dispatch;

import static org.assertj.core.api.Assertions.assertThat;
import static org.robograph.dispatch.Nets.on;
import static org.robograph.dispatch.Nets.onTimer;
import static org.robograph.dispatch.Nets.publish;
import static org.robograph.dispatch.Nets.runChild;
import static org.robograph.dispatch.Nets.startTimer;
import static org.robograph.dispatch.Nets.transition;
import static org.robograph.dispatch.TestRig.map;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.robograph.dispatch.engine.InstanceState;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.ValueType;

/** NET-FORMAT.md "Dispatcher messages": requests, the serial slot, children, cancel rules, status. */
public class RequestsTest {
    /** Publishes {@code working} with its id on entry; ends on {@code done} addressed by id. */
    static final PetriNet WORK = PetriNet.builder("WORK")
            .parameter(Parameter.withDefault("tag", ValueType.STRING, "'w'"))
            .markedPlace("busy", publish("working", "tag", "params.tag")).finalPlace("end")
            .transition(transition("done", 0, on("done"), "msg.tag == params.tag"))
            .chain("busy", "done", "end")
            .build();

    public static PetriNet workNet() {
        return WORK;
    }

    static Map<String, Object> serial(String id, int priority) {
        return map("net", "WORK", "id", id, "mode", "serial", "priority", priority, "args", map("tag", id));
    }

    static List<Object> workingTags(TestRig rig) {
        return rig.ofType("working").stream().map(m -> m.data().get("tag")).toList();
    }

    @Test
    void serialTasksRunOneAtATimeByPriorityThenArrival() {
        TestRig rig = new TestRig(WORK)
                .request(serial("a", 0)).request(serial("b", 0)).request(serial("c", 0)).request(serial("d", 0));
        rig.request(map("net", "WORK", "id", "a2", "mode", "serial", "priority", 0, "args", map("tag", "a2")));
        assertThat(workingTags(rig)).containsExactly("a");
        assertThat(rig.ofType(Dispatcher.ACCEPTED).stream().map(m -> m.data().get("queued")))
                .containsExactly(0, 1, 2, 3, 4);
        rig.send("done", "tag", "a");
        assertThat(workingTags(rig)).containsExactly("a", "b");
        rig.send("done", "tag", "b").send("done", "tag", "c");
        assertThat(workingTags(rig)).containsExactly("a", "b", "c", "d");
    }

    @Test
    void preemptedTaskResumesWhenThePreemptingOneEnds() {
        TestRig rig = new TestRig(WORK).request(serial("a", 0)).request(serial("low", 1)).request(serial("high", 0));
        rig.request(serial("q1", 0)).request(serial("q5", 0));
        rig.send("done", "tag", "low");
        assertThat(workingTags(rig)).containsExactly("a", "low", "a");
        assertThat(rig.history()).contains("suspended:a", "resumed:a");
    }

    @Test
    void parallelTasksStartAtOnce() {
        TestRig rig = new TestRig(WORK).request(serial("s", 0))
                .request(map("net", "WORK", "id", "p", "args", map("tag", "p")));
        assertThat(workingTags(rig)).containsExactly("s", "p");
    }

    @Test
    void preemptionSuspendsThenResumeRerunsEntryActionsAndTimersContinue() {
        PetriNet timed = PetriNet.builder("TIMED")
                .markedPlace("wait", publish("waiting")).place("armed").finalPlace("end")
                .transition(transition("arm", 0, on("arm"), null, startTimer("t", "10")))
                .transition(transition("expire", 0, onTimer("t"), null))
                .chain("wait", "arm", "armed").chain("armed", "expire", "end")
                .build();
        TestRig rig = new TestRig(WORK, timed)
                .request(map("net", "TIMED", "id", "low", "mode", "serial", "priority", 0))
                .send("arm").advance(4)
                .request(serial("high", 5));
        assertThat(rig.dispatcher.instance("low").orElseThrow().state()).isEqualTo(InstanceState.SUSPENDED);
        rig.advance(20).send("arm");
        assertThat(rig.dispatcher.instance("low")).isPresent();
        rig.send("done", "tag", "high");
        assertThat(rig.history()).containsSubsequence("suspended:low", "ended:high", "resumed:low");
        rig.advance(5.9);
        assertThat(rig.dispatcher.instance("low")).isPresent();
        rig.advance(0.1);
        assertThat(rig.end("low")).containsEntry("status", "ok");
        assertThat(rig.clock.seconds()).isEqualTo(30.0);
    }

    @Test
    void resumeRerunsTheEntryActionsOfMarkedPlaces() {
        TestRig rig = new TestRig(WORK).request(serial("low", 0)).request(serial("high", 1));
        rig.send("done", "tag", "high");
        assertThat(workingTags(rig)).containsExactly("low", "high", "low");
    }

    @Test
    void suspendedInstanceIgnoresEvents() {
        TestRig rig = new TestRig(WORK).request(serial("low", 0)).request(serial("high", 1));
        rig.send("done", "tag", "low");
        assertThat(rig.dispatcher.instance("low")).isPresent();
    }

    @Test
    void onATieTheMostRecentlySuspendedResumesFirstBeforeQueuedOnes() {
        TestRig rig = new TestRig(WORK)
                .request(serial("a", 1))
                .request(serial("b", 2))
                .request(serial("q", 1))
                .request(serial("c", 3));
        // a suspended by b, b suspended by c; q queued at 1
        rig.send("done", "tag", "c");
        assertThat(workingTags(rig)).endsWith("b");
        rig.send("done", "tag", "b");
        assertThat(workingTags(rig)).endsWith("a");
        rig.send("done", "tag", "a");
        assertThat(workingTags(rig)).endsWith("q");
    }

    @Test
    void childrenRunInTheirParentsSlotAndDieWithIt() {
        PetriNet parent = PetriNet.builder("PARENT")
                .markedPlace("p", runChild("WORK", "'kid'", "tag", "'kid'")).finalPlace("end")
                .transition(transition("stop", 0, on("stop"), null))
                .chain("p", "stop", "end")
                .build();
        TestRig rig = new TestRig(WORK, parent)
                .request(map("net", "PARENT", "id", "par", "mode", "serial"))
                .request(serial("waiting", 0));
        assertThat(workingTags(rig)).containsExactly("kid");
        assertThat(rig.dispatcher.instance("kid").orElseThrow().task().parent()).contains("par");
        rig.send("stop");
        assertThat(rig.end("kid")).containsEntry("status", "cancelled");
        assertThat(rig.end("par")).containsEntry("status", "ok");
        assertThat(workingTags(rig)).containsExactly("kid", "waiting");
    }

    @Test
    void childrenAreSuspendedAndResumedWithTheirParent() {
        PetriNet parent = PetriNet.builder("PARENT")
                .markedPlace("p", runChild("WORK", "'kid'", "tag", "'kid'")).finalPlace("end")
                .transition(transition("stop", 0, on("stop"), null))
                .chain("p", "stop", "end")
                .build();
        TestRig rig = new TestRig(WORK, parent)
                .request(map("net", "PARENT", "id", "par", "mode", "serial"))
                .request(serial("high", 1));
        assertThat(rig.dispatcher.instance("kid").orElseThrow().state()).isEqualTo(InstanceState.SUSPENDED);
        rig.send("done", "tag", "high");
        assertThat(rig.dispatcher.instance("kid").orElseThrow().state()).isEqualTo(InstanceState.RUNNING);
        assertThat(rig.ofType(Dispatcher.REJECTED)).isEmpty();
        assertThat(workingTags(rig)).containsExactly("kid", "high", "kid");
    }

    @Test
    void childRequestedByAParentThatWasJustPreemptedStartsWhenTheParentResumes() {
        org.robograph.nets.model.Action runHigh = new org.robograph.nets.model.Action.RunNet("WORK",
                java.util.Optional.of(org.robograph.nets.model.Expr.of("'high'")),
                java.util.Optional.of(org.robograph.nets.model.Expr.of("'r1/dispatch'")),
                java.util.Optional.of(org.robograph.nets.model.RunMode.SERIAL),
                java.util.Optional.of(org.robograph.nets.model.Expr.of("5")),
                List.of(org.robograph.nets.model.NamedExpr.of("tag", "'high'")));
        PetriNet parent = PetriNet.builder("PARENT")
                .markedPlace("p").place("q").finalPlace("end")
                .transition(transition("go", 0, null, null, runHigh, runChild("WORK", "'kid'", "tag", "'kid'")))
                .transition(transition("stop", 0, on("stop"), null))
                .chain("p", "go", "q").chain("q", "stop", "end")
                .build();
        TestRig rig = new TestRig(WORK, parent).request(map("net", "PARENT", "id", "par", "mode", "serial"));
        assertThat(workingTags(rig)).containsExactly("high");
        assertThat(rig.dispatcher.instance("kid").orElseThrow().state()).isEqualTo(InstanceState.QUEUED);
        rig.send("done", "tag", "high");
        assertThat(rig.dispatcher.instance("kid").orElseThrow().state()).isEqualTo(InstanceState.RUNNING);
        assertThat(workingTags(rig)).containsExactly("high", "kid");
    }

    @Test
    void cancelByTheOwnerSucceeds() {
        TestRig rig = new TestRig(WORK).request(serial("a", 0));
        rig.module.publish(Dispatcher.CANCEL, map("id", "a", "reason", "no longer needed"), java.util.Optional.of("r1/dispatch"));
        assertThat(rig.end("a")).containsEntry("status", "cancelled");
    }

    @Test
    void cancelWithHigherPrioritySucceedsForAnotherSender() {
        TestRig rig = new TestRig(WORK).request(serial("a", 2));
        rig.bus.client("r1/other").publish(Dispatcher.CANCEL, map("id", "a", "priority", 3), java.util.Optional.of("r1/dispatch"));
        assertThat(rig.end("a")).containsEntry("status", "cancelled");
    }

    @Test
    void cancelByAnotherSenderWithoutHigherPriorityIsRefused() {
        TestRig rig = new TestRig(WORK).request(serial("a", 2));
        List<org.robograph.dispatch.bus.BusMessage> replies = new java.util.ArrayList<>();
        org.robograph.dispatch.bus.Bus other = rig.bus.client("r1/other");
        other.subscribe(Dispatcher.REJECTED, "*", replies::add);
        other.publish(Dispatcher.CANCEL, map("id", "a", "priority", 2), java.util.Optional.of("r1/dispatch"));
        assertThat(rig.dispatcher.instance("a")).isPresent();
        assertThat(replies).singleElement().satisfies(m -> assertThat((String) m.data().get("reason")).contains("not the owner"));
    }

    @Test
    void cancellingAQueuedTaskDequeuesIt() {
        TestRig rig = new TestRig(WORK).request(serial("a", 0)).request(serial("b", 0));
        rig.module.publish(Dispatcher.CANCEL, map("id", "b"), java.util.Optional.of("r1/dispatch"));
        assertThat(rig.end("b")).containsEntry("status", "cancelled");
        assertThat(rig.history()).contains("queued:b", "dequeued:b");
        rig.send("done", "tag", "a");
        assertThat(workingTags(rig)).containsExactly("a");
    }

    @Test
    void missingParameterIsRejectedNamingIt() {
        PetriNet net = PetriNet.builder("P").parameter(Parameter.required("x", ValueType.NUMBER)).markedPlace("p").build();
        TestRig rig = new TestRig(net).request(map("net", "P", "id", "p"));
        assertThat((String) rig.rejected().get("reason")).contains("'x'");
        assertThat(rig.dispatcher.instance("p")).isEmpty();
    }

    @Test
    void wrongParameterTypeIsRejectedNamingIt() {
        PetriNet net = PetriNet.builder("P").parameter(Parameter.required("x", ValueType.NUMBER)).markedPlace("p").build();
        TestRig rig = new TestRig(net).request(map("net", "P", "id", "p", "args", map("x", "far")));
        assertThat((String) rig.rejected().get("reason")).contains("'x'").contains("number");
    }

    @Test
    void undeclaredArgumentIsRejected() {
        PetriNet net = PetriNet.builder("P").markedPlace("p").build();
        TestRig rig = new TestRig(net).request(map("net", "P", "id", "p", "args", map("zz", 1)));
        assertThat((String) rig.rejected().get("reason")).contains("'zz'");
    }

    @Test
    void defaultsFillMissingParameters() {
        TestRig rig = new TestRig(WORK).request(map("net", "WORK", "id", "w"));
        assertThat(rig.dispatcher.instance("w").orElseThrow().params()).containsEntry("tag", "w");
    }

    @Test
    void unknownNetIsRejected() {
        TestRig rig = new TestRig().request(map("net", "NOPE", "id", "x"));
        assertThat(rig.rejected()).containsEntry("reason", "unknown net 'NOPE'").containsEntry("id", "x");
    }

    @Test
    void idInUseIsRejected() {
        TestRig rig = new TestRig(WORK).request(map("net", "WORK", "id", "w")).request(map("net", "WORK", "id", "w"));
        assertThat((String) rig.rejected().get("reason")).contains("in use");
    }

    @Test
    void requestsFromOutsideTheScopeAreIgnoredUnlessAddressed() {
        TestRig rig = new TestRig(WORK);
        rig.bus.client("r2/mod").publish(Dispatcher.RUN, map("net", "WORK", "id", "x"), java.util.Optional.empty());
        assertThat(rig.dispatcher.instance("x")).isEmpty();
        rig.bus.client("fleet/dispatch").publish(Dispatcher.RUN, map("net", "WORK", "id", "y"), java.util.Optional.of("r1/dispatch"));
        assertThat(rig.dispatcher.instance("y").orElseThrow().task().owner()).isEqualTo("fleet/dispatch");
    }

    @Test
    void statusEventsAreNumberedAndBroadcast() {
        TestRig rig = new TestRig(WORK).request(serial("a", 0)).send("done", "tag", "a");
        List<Long> seqs = rig.ofType(Dispatcher.STATUS).stream().map(m -> ((Number) m.data().get("seq")).longValue()).toList();
        assertThat(seqs).containsExactly(1L, 2L, 3L);
        assertThat(rig.ofType(Dispatcher.STATUS).get(1).data()).containsEntry("kind", "fired")
                .containsEntry("transition", "done").containsEntry("marking", List.of("end"))
                .containsEntry("dispatcher", "r1/dispatch");
    }

    @Test
    void endGoesToTheRequester() {
        TestRig rig = new TestRig(WORK).request(serial("a", 0)).send("done", "tag", "a");
        assertThat(rig.ofType(Dispatcher.END)).singleElement().satisfies(m -> assertThat(m.to()).contains("r1/mod"));
    }

    @Test
    void snapshotShowsNetsInstancesAndQueues() {
        TestRig rig = new TestRig(WORK).request(serial("a", 0)).request(serial("b", 0))
                .request(map("net", "WORK", "id", "p"));
        Snapshot s = rig.dispatcher.snapshotNow();
        assertThat(s.nets()).containsValue("WORK");
        assertThat(s.instances()).extracting(Snapshot.InstanceView::id).containsExactly("a", "b", "p");
        assertThat(s.serialRunning()).contains("a");
        assertThat(s.queued()).containsExactly("b");
        assertThat(s.instances().get(0).marking()).containsExactly("busy");
        assertThat(rig.bus.query("ide/x", Dispatcher.SNAPSHOT, Map.of(), "r1/dispatch")).isPresent();
    }

    @Test
    void definitionQueryGivesTheCanonicalXmlOfANetTheSnapshotLists() {
        TestRig rig = new TestRig(WORK).request(serial("a", 0));
        String hash = rig.dispatcher.snapshotNow().nets().keySet().iterator().next();
        Map<String, Object> reply = rig.bus.query("ide/x", Dispatcher.DEFINITION, Map.of("hash", hash), "r1/dispatch")
                .orElseThrow();
        assertThat(reply).containsEntry("hash", hash).containsEntry("name", "WORK");
        assertThat(org.robograph.nets.xml.NetReader.read((String) reply.get("xml"), "reply").name()).isEqualTo("WORK");
        assertThat(rig.bus.query("ide/x", Dispatcher.DEFINITION, Map.of("hash", "0000"), "r1/dispatch").orElseThrow())
                .containsKey("error");
    }
}
