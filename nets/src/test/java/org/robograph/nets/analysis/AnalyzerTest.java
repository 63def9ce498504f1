package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;

class AnalyzerTest {
    private static final Analyzer.Options OPTIONS = Analyzer.Options.defaults();

    private static PtNet pt(List<PtNet.Place> places, List<String> transitions, List<PtNet.Arc> arcs) {
        return new PtNet("n", "n", places, transitions.stream()
                .map(t -> new PtNet.Transition(t, t, Optional.empty())).toList(), arcs, false);
    }

    private static PtNet.Place place(String id, long tokens) {
        return new PtNet.Place(id, id, tokens, false, Optional.empty());
    }

    private static PtNet.Arc arc(String from, String to, long w) {
        return new PtNet.Arc(from + "_" + to, from, to, w, ArcKind.NORMAL);
    }

    @Test
    void unboundedPtNetIsProvedUnboundedWithARepeatableSequence() {
        PtNet net = pt(List.of(place("p", 1), place("q", 0)), List.of("t"),
                List.of(arc("p", "t", 1), arc("t", "p", 1), arc("t", "q", 1)));
        AnalysisReport r = Analyzer.analyzePt(net, OPTIONS);
        assertThat(r.complete()).isFalse();
        assertThat(r.bounded()).contains(false);
        assertThat(r.safe()).contains(false);
        assertThat(r.unboundedWitness()).isPresent();
        assertThat(r.structurallyBounded()).isEmpty();
        assertThat(r.hasProblems()).isTrue();
    }

    @Test
    void weightsAndContactSituationsUnderPtSemantics() {
        PtNet net = pt(List.of(place("a", 2), place("b", 0), place("c", 0)), List.of("t", "u"),
                List.of(arc("a", "t", 2), arc("t", "b", 3), arc("b", "u", 1), arc("u", "c", 1)));
        AnalysisReport r = Analyzer.analyzePt(net, OPTIONS);
        assertThat(r.complete()).isTrue();
        assertThat(r.states()).isEqualTo(5);
        assertThat(r.placeBounds()).isEqualTo(Map.of("a", 2L, "b", 3L, "c", 3L));
        assertThat(r.safe()).contains(false);
        Witness w = r.unsafeWitness().orElseThrow();
        assertThat(w.sequence()).isEmpty();
        assertThat(w.marking()).containsEntry("a", 2L);
        assertThat(r.deadlocks()).singleElement().satisfies(d -> {
            assertThat(PtReplay.replay(net, d.sequence())).isEqualTo(Map.of("c", 3L));
            assertThat(d.sequence()).containsExactly("t", "u", "u", "u");
        });
    }

    @Test
    void inhibitorAndReadArcsUnderPtSemantics() {
        PtNet net = pt(List.of(place("p", 1), place("q", 0), place("r", 1)), List.of("t", "u"),
                List.of(arc("p", "t", 1), arc("t", "q", 1),
                        new PtNet.Arc("inh", "q", "u", 1, ArcKind.INHIBITOR),
                        new PtNet.Arc("rd", "r", "u", 1, ArcKind.READ), arc("u", "p", 1)));
        AnalysisReport r = Analyzer.analyzePt(net, OPTIONS);
        // u needs q empty and r marked; it only adds to p, blocked once t has fired
        assertThat(r.states()).isGreaterThan(1);
        for (Witness d : r.deadlocks()) {
            assertThat(PtReplay.replay(net, d.sequence())).isEqualTo(d.marking());
            assertThat(PtReplay.enabledAny(net, d.marking())).isFalse();
        }
    }

    @Test
    void binarySemanticsBlocksFiringIntoAMarkedPlace() {
        PetriNet net = PetriNet.builder("contact").markedPlace("a").markedPlace("b").finalPlace("end")
                .transition("t").chain("a", "t", "b")
                .transition("f").chain("b", "f", "end")
                .build();
        AnalysisReport binary = Analyzer.analyzeBinary(net, OPTIONS);
        AnalysisReport pt = Analyzer.analyzePt(net, OPTIONS);
        assertThat(binary.safe()).contains(true);
        assertThat(pt.safe()).contains(false);
        assertThat(pt.unsafeWitness().orElseThrow().sequence()).containsExactly("t");
        // binary: t waits until f has emptied b; then f is blocked by the mark on end
        assertThat(binary.states()).isEqualTo(3);
        assertThat(binary.deadlocks()).singleElement()
                .satisfies(d -> ScalableNetsTest.assertWitness(net, d));
    }

    @Test
    void properEndingIsRecognisedAndDeadTransitionsReported() {
        PetriNet net = PetriNet.builder("task").markedPlace("start").place("never").finalPlace("end")
                .transition("go").chain("start", "go", "end")
                .transition("ghost").chain("never", "ghost", "end")
                .build();
        AnalysisReport r = Analyzer.analyzeBinary(net, OPTIONS);
        assertThat(r.deadMarkings()).isEqualTo(1);
        assertThat(r.deadlockCount()).isZero();
        assertThat(r.properEndingAlwaysReachable()).contains(true);
        assertThat(r.deadTransitions()).contains(List.of("ghost"));
        assertThat(r.quasiLive()).contains(false);
        assertThat(r.problems()).singleElement().asString().contains("ghost");
    }

    @Test
    void aLoopWithoutExitIsReportedWithTheMarkingAndItsSequence() {
        PetriNet net = PetriNet.builder("loop").markedPlace("a").place("b").place("c").finalPlace("end")
                .transition("choose_loop").chain("a", "choose_loop", "b")
                .transition("choose_end").chain("a", "choose_end", "end")
                .transition("spin1").chain("b", "spin1", "c")
                .transition("spin2").chain("c", "spin2", "b")
                .build();
        AnalysisReport r = Analyzer.analyzeBinary(net, OPTIONS);
        assertThat(r.deadlockCount()).isZero();
        assertThat(r.properEndingAlwaysReachable()).contains(false);
        Witness w = r.noEndingWitness().orElseThrow();
        assertThat(w.sequence()).containsExactly("choose_loop");
        assertThat(w.marking()).containsOnlyKeys("b");
        ScalableNetsTest.assertWitness(net, w);
    }

    @Test
    void transitionsWaitingOnTheSameMessageTogetherAreARace() {
        PetriNet net = PetriNet.builder("race").markedPlace("go").finalPlace("end")
                .transition("stop", Trigger.OnMessage.of("autonomous_stopped"), "msg.reached")
                .transition("no_goal", Trigger.OnMessage.of("autonomous_stopped"), "!msg.reached")
                .transition("timeout", new Trigger.OnTimer("go"), null)
                .arc("go", "stop").arc("stop", "end").arc("go", "no_goal").arc("no_goal", "end")
                .arc("go", "timeout").arc("timeout", "end")
                .build();
        AnalysisReport r = Analyzer.analyzeBinary(net, OPTIONS);
        assertThat(r.races()).singleElement().satisfies(race -> {
            assertThat(List.of(race.first(), race.second())).containsExactly("stop", "no_goal");
            assertThat(race.trigger()).isEqualTo("message autonomous_stopped");
            assertThat(race.conflict()).isTrue();
            assertThat(race.guarded()).isTrue();
            assertThat(race.witness().sequence()).isEmpty();
        });
        assertThat(r.hasProblems()).isFalse();
    }

    @Test
    void subNetCallsAreCheckedAgainstTheCalledNetsParameters() {
        PetriNet callee = PetriNet.builder("GO_POINT").parameter(Parameter.required("x", ValueType.NUMBER))
                .parameter(Parameter.required("y", ValueType.NUMBER))
                .parameter(Parameter.withDefault("timeout", ValueType.NUMBER, "120")).build();
        Action call = new Action.RunNet("GO_POINT", Optional.empty(), Optional.empty(), Optional.empty(),
                Optional.empty(), List.of(NamedExpr.of("x", "1"), NamedExpr.of("speed", "2")));
        Action missing = new Action.RunNet("NOPE", Optional.empty(), Optional.empty(), Optional.empty(),
                Optional.empty(), List.of());
        PetriNet net = PetriNet.builder("caller").markedPlace("a", call, missing).finalPlace("end")
                .transition("t").chain("a", "t", "end").build();
        AnalysisReport r = Analyzer.analyzeBinary(net,
                OPTIONS.withLibrary(name -> name.equals("GO_POINT") ? Optional.of(callee) : Optional.empty()));
        assertThat(r.subnetProblems()).hasSize(3);
        assertThat(String.join("\n", r.subnetProblems())).contains("argument 'speed'", "required parameter 'y'",
                "'NOPE', which is not in the library");
        assertThat(r.hasProblems()).isTrue();
    }

    @Test
    void transitionInvariantsReproduceTheMarking() {
        PetriNet net = ScalableNets.mutex(3);
        AnalysisReport r = Analyzer.analyzeBinary(net, OPTIONS);
        long[][] c = Invariants.incidence(PtNet.of(net));
        for (Map<String, Long> x : r.tInvariants()) {
            for (int p = 0; p < c.length; p++) {
                long sum = 0;
                for (int t = 0; t < c[p].length; t++) {
                    sum += c[p][t] * x.getOrDefault(net.transitions().get(t).id(), 0L);
                }
                assertThat(sum).isZero();
            }
        }
        assertThat(r.tInvariants()).hasSize(3);
    }
}
