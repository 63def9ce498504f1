package org.robograph.dispatch.engine;

import static org.assertj.core.api.Assertions.assertThat;
import static org.robograph.dispatch.Nets.log;
import static org.robograph.dispatch.Nets.on;
import static org.robograph.dispatch.Nets.onTimer;
import static org.robograph.dispatch.Nets.publish;
import static org.robograph.dispatch.Nets.set;
import static org.robograph.dispatch.Nets.startTimer;
import static org.robograph.dispatch.Nets.transition;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.TestRig;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

/** NET-FORMAT.md "Execution" and "Ordering and edge cases", one behaviour per test. */
class ExecutionTest {

    @Test
    void startRunsEntryActionsOfMarkedPlacesInDeclarationOrderThenSettles() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("a", publish("A"))
                .markedPlace("b", publish("B"))
                .place("c", publish("C"))
                .transition("t", publish("T"))
                .chain("b", "t", "c")
                .build();
        TestRig rig = new TestRig(net).run("N", "n");
        assertThat(rig.types()).containsSubsequence("A", "B", "T", "C");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("a", "c");
    }

    @Test
    void firingRunsTransitionActionsThenEntryActionsOfEachOutputPlace() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p")
                .place("q1", publish("Q1"))
                .place("q2", publish("Q2"))
                .transition(transition("t", 0, on("go"), null, publish("T")))
                .arc("p", "t").arc("t", "q2").arc("t", "q1")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.types()).containsSubsequence("T", "Q1", "Q2");
    }

    @Test
    void placeInPreAndPostIsReenteredAndItsActionsRunAgain() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p", publish("P"))
                .transition(transition("t", 0, on("go"), null))
                .arc("p", "t").arc("t", "p")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go").send("go");
        assertThat(rig.types().stream().filter("P"::equals)).hasSize(3);
    }

    @Test
    void readArcTestsWithoutReentering() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("r", publish("R"))
                .markedPlace("p")
                .place("q")
                .transition(transition("t", 0, on("go"), null))
                .arc("r", "t", ArcKind.READ).arc("p", "t").arc("t", "q")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.types().stream().filter("R"::equals)).hasSize(1);
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("q", "r");
    }

    @Test
    void contactFreeRuleBlocksFiringIntoAMarkedPlace() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p").markedPlace("q")
                .transition(transition("t", 0, on("go"), null))
                .arc("p", "t").arc("t", "q")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.history()).doesNotContain("fired:n:t");
    }

    @Test
    void messageFiresOnlyTransitionsWhoseTriggerMatchesAndGuardHolds() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p").place("ok").place("bad")
                .transition(transition("yes", 0, on("answer"), "msg.ok"))
                .transition(transition("other", 0, on("other"), null))
                .arc("p", "yes").arc("yes", "ok").arc("p", "other").arc("other", "bad")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("answer", "ok", false);
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("p");
        rig.send("answer", "ok", true);
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("ok");
    }

    @Test
    void conflictingTransitionsFireAtMostOneByPriorityThenDeclarationOrder() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p").place("a").place("b").place("c")
                .transition(transition("first", 0, on("go"), null))
                .transition(transition("second", 0, on("go"), null))
                .transition(transition("urgent", 5, on("go"), null))
                .arc("p", "first").arc("first", "a").arc("p", "second").arc("second", "b")
                .arc("p", "urgent").arc("urgent", "c")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("c");
        assertThat(rig.history().stream().filter(h -> h.startsWith("fired"))).containsExactly("fired:n:urgent");
    }

    @Test
    void equalPriorityConflictGoesToTheFirstDeclared() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p").place("a").place("b")
                .transition(transition("first", 0, on("go"), null))
                .transition(transition("second", 0, on("go"), null))
                .arc("p", "first").arc("first", "a").arc("p", "second").arc("second", "b")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("a");
    }

    @Test
    void aTransitionEnabledByAnEarlierFiringOfTheSameEventWaitsForTheNextOne() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p1").place("p2").place("p3")
                .transition(transition("t1", 0, on("go"), null))
                .transition(transition("t2", 0, on("go"), null))
                .chain("p1", "t1", "p2").chain("p2", "t2", "p3")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("p2");
        rig.send("go");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("p3");
    }

    @Test
    void oneMessageFiresParallelBranches() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p1").markedPlace("p2").place("q1").place("q2")
                .transition(transition("t1", 0, on("go"), null))
                .transition(transition("t2", 0, on("go"), null))
                .chain("p1", "t1", "q1").chain("p2", "t2", "q2")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("q1", "q2");
    }

    @Test
    void guardsSeeVariablesAsEarlierFiringsOfTheSameStepLeftThem() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of("n", ValueType.INTEGER, "0"))
                .markedPlace("p1").markedPlace("p2").place("q1").place("q2")
                .transition(transition("t1", 0, on("go"), "vars.n == 0", set("n", "1")))
                .transition(transition("t2", 0, on("go"), "vars.n == 0", set("n", "2")))
                .chain("p1", "t1", "q1").chain("p2", "t2", "q2")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        NetInstance i = rig.instance("n").orElseThrow();
        assertThat(i.markedPlaces()).containsExactly("p2", "q1");
        assertThat(i.vars()).containsEntry("n", 1);
    }

    @Test
    void earlierFiringCanDisableALaterCandidate() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p").markedPlace("x").place("q").place("y")
                .transition(transition("t1", 1, on("go"), null))
                .transition(transition("t2", 0, on("go"), null))
                .arc("p", "t1").arc("t1", "q").arc("x", "t1").arc("t1", "x")
                .arc("p", "t2").arc("t2", "y")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("q", "x");
    }

    @Test
    void settleFiresImmediatesUntilNoneIsLeftRescanningFromTheTop() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of("trace", ValueType.STRING, "''"))
                .markedPlace("a").place("b").finalPlace("c")
                .transition(transition("late", 0, null, null, set("trace", "vars.trace + 'L'")))
                .transition(transition("early", 1, null, null, set("trace", "vars.trace + 'E'")))
                .chain("a", "early", "b").chain("b", "late", "c")
                .build();
        TestRig rig = new TestRig(net).run("N", "n");
        assertThat(rig.end("n")).containsEntry("status", "ok");
        assertThat(rig.history()).containsSubsequence("fired:n:early", "fired:n:late");
    }

    @Test
    void exactlyTenThousandFiringsInOneSettleAreAllowed() {
        TestRig rig = new TestRig(countingNet(9_999)).run("COUNT", "c");
        assertThat(rig.end("c")).containsEntry("status", "ok");
    }

    @Test
    void moreThanTenThousandFiringsInOneSettleIsALivelock() {
        TestRig rig = new TestRig(countingNet(10_000)).run("COUNT", "c");
        Map<String, Object> end = rig.end("c");
        assertThat(end).containsEntry("status", "error");
        assertThat((String) end.get("error")).contains("livelock");
    }

    /** {@code loops} firings of a self-loop, then one into the final place. */
    private static PetriNet countingNet(int loops) {
        return PetriNet.builder("COUNT")
                .variable(Variable.of("n", ValueType.INTEGER, "0"))
                .markedPlace("a").finalPlace("done")
                .transition(transition("loop", 1, null, "vars.n < " + loops, set("n", "vars.n + 1")))
                .transition(transition("finish", 0, null, "vars.n >= " + loops))
                .arc("a", "loop").arc("loop", "a").chain("a", "finish", "done")
                .build();
    }

    @Test
    void endsWhenEveryMarkedPlaceIsFinalWithResultFromVarsReturn() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of(Variable.RETURN, ValueType.STRING, "'none'"))
                .markedPlace("p").markedPlace("q").finalPlace("f")
                .transition(transition("t", 0, on("go"), null, set("return", "'done'")))
                .chain("p", "t", "f")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.instance("n")).isPresent();
        assertThat(rig.ofType(Dispatcher.END)).isEmpty();

        PetriNet single = PetriNet.builder("S")
                .variable(Variable.of(Variable.RETURN, ValueType.STRING, "'none'"))
                .markedPlace("p").finalPlace("f")
                .transition(transition("t", 0, on("go"), null, set("return", "'done'")))
                .chain("p", "t", "f")
                .build();
        rig.add(single).run("S", "s").send("go");
        assertThat(rig.end("s")).containsEntry("status", "ok").containsEntry("result", "done");
        assertThat(rig.instance("s")).isEmpty();
    }

    @Test
    void withoutFinalPlacesEndsWhenNothingIsMarked() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p")
                .transition(transition("t", 0, on("go"), null))
                .arc("p", "t")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.end("n")).containsEntry("status", "ok").containsEntry("result", null);
    }

    @Test
    void endIsCheckedOnlyAfterTheStepAndItsSettle() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p").finalPlace("f").place("g", publish("AFTER"))
                .transition(transition("t", 0, on("go"), null))
                .transition(transition("more", 0, null, null))
                .chain("p", "t", "f").arc("f", "more").arc("more", "f").arc("more", "g")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go");
        assertThat(rig.types()).contains("AFTER");
        assertThat(rig.instance("n")).isPresent();
    }

    @Test
    void failingGuardEndsOnlyThatInstanceWithAnErrorNamingTheTransition() {
        PetriNet bad = PetriNet.builder("BAD")
                .markedPlace("p").place("q")
                .transition(transition("stop", 0, on("go"), "msg.reached"))
                .chain("p", "stop", "q")
                .build();
        PetriNet good = PetriNet.builder("GOOD")
                .markedPlace("p").place("q", publish("GOOD_MOVED"))
                .transition(transition("t", 0, on("go"), null))
                .chain("p", "t", "q")
                .build();
        TestRig rig = new TestRig(bad, good).run("BAD", "b").run("GOOD", "g").send("go");
        Map<String, Object> end = rig.end("b");
        assertThat(end).containsEntry("status", "error");
        assertThat((String) end.get("error")).startsWith("transition 'stop'").contains("reached");
        assertThat(rig.types()).contains("GOOD_MOVED");
        assertThat(rig.instance("g")).isPresent();
    }

    @Test
    void failingPlaceActionNamesThePlace() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("start", publish("X", "v", "msg.nothing"))
                .build();
        TestRig rig = new TestRig(net).run("N", "n");
        assertThat((String) rig.end("n").get("error")).startsWith("place 'start'");
    }

    @Test
    void lastIsNullBeforeTheFirstMessageThenTheLatestInScope() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of("seen", ValueType.ANY, "null"))
                .markedPlace("p")
                .transition(transition("t", 0, on("check"), null, set("seen", "last('pose') == null ? 'none' : last('pose').x")))
                .arc("p", "t").arc("t", "p")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("check");
        assertThat(rig.instance("n").orElseThrow().vars()).containsEntry("seen", "none");
        rig.send("pose", "x", 1).send("pose", "x", 2).sendFrom("r2/loc", "pose", "x", 99).send("check");
        assertThat(rig.instance("n").orElseThrow().vars()).containsEntry("seen", 2);
    }

    @Test
    void lastWithAPatternLooksAtThatSender() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of("seen", ValueType.ANY, "null"))
                .markedPlace("p")
                .transition(transition("t", 0, on("check"), null, set("seen", "last('pose', 'r2/*').x")))
                .transition(transition("never", 0, on("pose", "r2/*"), "false"))
                .arc("p", "t").arc("t", "p").arc("p", "never").arc("never", "p")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("pose", "x", 1).sendFrom("r2/loc", "pose", "x", 7)
                .send("check");
        assertThat(rig.instance("n").orElseThrow().vars()).containsEntry("seen", 7);
    }

    @Test
    void messagesFromOutsideTheScopeAreIgnoredUnlessTheTriggerNamesTheSender() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p").markedPlace("x").place("q").place("y")
                .transition(transition("scoped", 0, on("go"), null))
                .transition(transition("fleet", 0, on("order", "fleet/*"), null))
                .chain("p", "scoped", "q").chain("x", "fleet", "y")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").sendFrom("r2/mod", "go").sendFrom("r1/mod", "order");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("p", "x");
        rig.sendFrom("fleet/dispatch", "order").sendFrom("r1/other", "go");
        assertThat(rig.instance("n").orElseThrow().markedPlaces()).containsExactly("q", "y");
    }

    @Test
    void timerExpiryFiresTimerTransitionAndTimerFunctionsReport() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of("r", ValueType.ANY, "null"))
                .markedPlace("p", startTimer("t", "10"))
                .place("q").finalPlace("f")
                .transition(transition("probe", 0, on("probe"), null,
                        set("r", "[timer.running('t'), timer.elapsed('t'), timer.remaining('t')]")))
                .transition(transition("expire", 0, onTimer("t"), null))
                .arc("p", "probe").arc("probe", "q").chain("q", "expire", "f")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").advance(4).send("probe");
        assertThat(rig.instance("n").orElseThrow().vars().get("r")).isEqualTo(List.of(true, 4.0, 6.0));
        rig.advance(5.9);
        assertThat(rig.instance("n")).isPresent();
        rig.advance(0.1);
        assertThat(rig.end("n")).containsEntry("status", "ok");
        assertThat(rig.clock.seconds()).isEqualTo(10.0);
    }

    @Test
    void timersDueAtTheSameTimeExpireInTheOrderTheyWereStarted() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("s", startTimer("later_declared", "5"), startTimer("first_declared", "5"))
                .markedPlace("wa").markedPlace("wb").place("da").place("db")
                .transition(transition("on_first", 0, onTimer("first_declared"), null))
                .transition(transition("on_later", 0, onTimer("later_declared"), null))
                .chain("wa", "on_first", "da").chain("wb", "on_later", "db")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").advance(5);
        assertThat(rig.history().stream().filter(h -> h.startsWith("fired")))
                .containsExactly("fired:n:on_later", "fired:n:on_first");
    }

    @Test
    @SuppressWarnings("unchecked")
    void statusCarriesTheVariablesChangedSinceTheInstancesPreviousStatus() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of("n", ValueType.INTEGER, "0"))
                .variable(Variable.of("m", ValueType.INTEGER, "0"))
                .markedPlace("p")
                .transition(transition("t", 0, on("go"), null, set("n", "vars.n + 1")))
                .arc("p", "t").arc("t", "p")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("go").send("go");
        List<Map<String, Object>> vars = rig.ofType(Dispatcher.STATUS).stream()
                .map(m -> m.data()).filter(d -> "fired".equals(d.get("kind")))
                .map(d -> (Map<String, Object>) d.getOrDefault("vars", Map.of())).toList();
        assertThat(vars).containsExactly(Map.of(), Map.of("n", 1));
    }

    @Test
    void restartingATimerPushesItsExpiry() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p", startTimer("t", "5")).finalPlace("f")
                .transition(transition("again", 0, on("again"), null))
                .transition(transition("expire", 0, onTimer("t"), null))
                .arc("p", "again").arc("again", "p").chain("p", "expire", "f")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").advance(3).send("again").advance(3);
        assertThat(rig.instance("n")).isPresent();
        rig.advance(2);
        assertThat(rig.end("n")).containsEntry("status", "ok");
    }

    @Test
    void publishGoesToTheReceiverNamedByTo() {
        PetriNet net = PetriNet.builder("N")
                .markedPlace("p", new org.robograph.nets.model.Action.Publish("say", java.util.Optional.of(
                        org.robograph.nets.model.Expr.of("'r1/speech'")), List.of(), java.util.Optional.of(
                        org.robograph.nets.model.Expr.of("{'text': 'hi'}"))))
                .build();
        TestRig rig = new TestRig(net);
        java.util.List<org.robograph.dispatch.bus.BusMessage> speech = new java.util.ArrayList<>();
        rig.bus.client("r1/speech").subscribe("say", "*", speech::add);
        rig.run("N", "n");
        assertThat(rig.ofType("say")).isEmpty();
        assertThat(speech).singleElement().satisfies(m -> {
            assertThat(m.to()).contains("r1/speech");
            assertThat(m.data()).containsEntry("text", "hi");
        });
    }

    @Test
    void msgAndSenderAreSeenByGuardAndTransitionActions() {
        PetriNet net = PetriNet.builder("N")
                .variable(Variable.of("who", ValueType.ANY, "null"))
                .markedPlace("p").place("q")
                .transition(transition("t", 0, on("hello"), "msg.n > 1", set("who", "sender + ':' + msg.n")))
                .chain("p", "t", "q")
                .build();
        TestRig rig = new TestRig(net).run("N", "n").send("hello", "n", 2);
        assertThat(rig.instance("n").orElseThrow().vars()).containsEntry("who", "r1/mod:2");
    }

    @Test
    void logActionWritesALine() {
        PetriNet net = PetriNet.builder("N").markedPlace("p", log("'hello ' + params.who"))
                .parameter(org.robograph.nets.model.Parameter.required("who", ValueType.STRING))
                .build();
        TestRig rig = new TestRig(net).run("N", "n", "who", "world");
        assertThat(rig.logs).containsExactly("hello world");
    }

    @Test
    void instanceStartedDuringAStepDoesNotSeeThatStepsEvent() {
        PetriNet listener = PetriNet.builder("L")
                .markedPlace("p").finalPlace("f")
                .transition(transition("t", 0, on("go"), null))
                .chain("p", "t", "f")
                .build();
        PetriNet starter = PetriNet.builder("S")
                .markedPlace("p").place("q")
                .transition(transition("t", 0, on("go"), null, org.robograph.dispatch.Nets.runChild("L", "'child'")))
                .chain("p", "t", "q")
                .build();
        TestRig rig = new TestRig(listener, starter).run("S", "s").send("go");
        assertThat(rig.instance("child")).hasValueSatisfying(c -> assertThat(c.markedPlaces()).containsExactly("p"));
        rig.send("go");
        assertThat(rig.end("child")).containsEntry("status", "ok");
    }
}
