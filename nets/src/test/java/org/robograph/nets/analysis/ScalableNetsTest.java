package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.Marking;
import org.robograph.nets.model.PetriNet;

/** Binary analysis of the scalable families against their closed forms; every witness replayed through FiringRule. */
class ScalableNetsTest {
    private static final Analyzer.Options OPTIONS = Analyzer.Options.defaults();

    static Marking replay(PetriNet net, List<String> sequence) {
        FiringRule rule = FiringRule.of(net);
        Marking m = rule.initialMarking();
        for (String t : sequence) {
            int ti = rule.transitionIndex(t).orElseThrow();
            assertThat(rule.isEnabled(m, ti)).as("%s enabled after %s", t, rule.describe(m)).isTrue();
            m = rule.fire(m, ti);
        }
        return m;
    }

    static void assertWitness(PetriNet net, Witness w) {
        FiringRule rule = FiringRule.of(net);
        Marking reached = replay(net, w.sequence());
        assertThat(rule.describe(reached)).containsExactlyElementsOf(w.marking().keySet());
        assertThat(w.marking().values()).allMatch(v -> v == 1L);
    }

    @ParameterizedTest
    @ValueSource(ints = {2, 3, 4, 5, 6, 7, 8})
    void philosophersHaveThreeToTheNStatesAndReachableDeadlocks(int n) {
        PetriNet net = ScalableNets.philosophers(n);
        AnalysisReport r = Analyzer.analyzeBinary(net, OPTIONS);
        assertThat(r.complete()).isTrue();
        assertThat(r.states()).isEqualTo((long) Math.pow(3, n));
        assertThat(r.deadlockCount()).isEqualTo(2);
        assertThat(r.live()).contains(false);
        assertThat(r.quasiLive()).contains(true);
        assertThat(r.safe()).contains(true);
        assertThat(r.properEndingAlwaysReachable()).contains(false);
        for (Witness w : r.deadlocks()) {
            assertWitness(net, w);
            FiringRule rule = FiringRule.of(net);
            Marking dead = replay(net, w.sequence());
            for (int t = 0; t < rule.transitionCount(); t++) {
                assertThat(rule.isEnabled(dead, t)).isFalse();
            }
            assertThat(w.sequence()).hasSize(n);
        }
        assertWitness(net, r.noEndingWitness().orElseThrow());
        InvariantCheck.assertConstantOverReachableMarkings(PtNet.of(net), r.pInvariants());
    }

    @Test
    void philosophersFiveMatchTheContestEdgeCount() {
        AnalysisReport r = Analyzer.analyzeBinary(ScalableNets.philosophers(5), OPTIONS);
        assertThat(r.edges()).isEqualTo(945);
    }

    @ParameterizedTest
    @ValueSource(ints = {1, 2, 3, 5, 8, 10})
    void mutexHasClosedFormStatesAndIsLive(int n) {
        PetriNet net = ScalableNets.mutex(n);
        AnalysisReport r = Analyzer.analyzeBinary(net, OPTIONS);
        assertThat(r.states()).isEqualTo((n + 2L) << (n - 1));
        assertThat(r.deadlockCount()).isZero();
        assertThat(r.live()).contains(true);
        assertThat(r.deadTransitions()).contains(List.of());
        Map<String, Long> lockInvariant = new java.util.LinkedHashMap<>();
        lockInvariant.put("lock", 1L);
        for (int i = 0; i < n; i++) {
            lockInvariant.put("cs_" + i, 1L);
        }
        assertThat(r.pInvariants()).contains(lockInvariant);
        assertThat(r.structurallyBounded()).contains(true);
        InvariantCheck.assertConstantOverReachableMarkings(PtNet.of(net), r.pInvariants());
    }

    @ParameterizedTest
    @ValueSource(ints = {2, 3, 4, 6, 9})
    void tokenRingHasNTimesTwoToTheNStates(int n) {
        PetriNet net = ScalableNets.tokenRing(n);
        AnalysisReport r = Analyzer.analyzeBinary(net, OPTIONS);
        assertThat(r.states()).isEqualTo((long) n << n);
        assertThat(r.edges()).isEqualTo((long) n * (n + 1) << n);
        assertThat(r.live()).contains(true);
        assertThat(r.stableMarking()).contains(false);
        assertThat(r.tInvariants()).isNotEmpty();
    }

    @ParameterizedTest
    @ValueSource(ints = {3, 6})
    void ptSemanticsAgreesOnOneSafeNets(int n) {
        for (PetriNet net : List.of(ScalableNets.philosophers(n), ScalableNets.mutex(n), ScalableNets.tokenRing(n))) {
            AnalysisReport b = Analyzer.analyzeBinary(net, OPTIONS);
            AnalysisReport p = Analyzer.analyzePt(net, OPTIONS);
            assertThat(p.states()).isEqualTo(b.states());
            assertThat(p.edges()).isEqualTo(b.edges());
            assertThat(p.live()).isEqualTo(b.live());
        }
    }

    @Test
    void maxStatesGivesAnIncompleteResultWithUnknownLiveness() {
        AnalysisReport r = Analyzer.analyzeBinary(ScalableNets.mutex(10),
                OPTIONS.withLimits(new Limits(100, Limits.DEFAULT.maxMemory())));
        assertThat(r.complete()).isFalse();
        assertThat(r.states()).isEqualTo(100);
        assertThat(r.stopReason()).contains("max-states");
        assertThat(r.live()).isEmpty();
        assertThat(r.deadTransitions()).isEmpty();
    }

    @Test
    void maxMemoryGivesAnIncompleteResultNotAnError() {
        AnalysisReport r = Analyzer.analyzeBinary(ScalableNets.tokenRing(16),
                OPTIONS.withLimits(new Limits(Long.MAX_VALUE, 8L << 20)));
        assertThat(r.complete()).isFalse();
        assertThat(r.stopReason()).contains("max-memory");
        assertThat(r.memoryBytes()).isLessThanOrEqualTo(8L << 20);
    }
}
