package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.PetriNet;

/**
 * Exploring with helper threads gives the very graph one thread gives: the same numbering, markings, parents
 * and edges in the same order, complete or stopped by a limit; and no helper outlives its exploration.
 */
class ParallelExplorationTest {
    private static final Limits UNLIMITED = new Limits(Long.MAX_VALUE, 1L << 30);

    @ParameterizedTest
    @ValueSource(ints = {2, 3, 5})
    void philosophersGiveTheSameGraphWithAnyNumberOfThreads(int threads) {
        BinarySemantics sem = new BinarySemantics(FiringRule.of(ScalableNets.philosophers(11)));
        StateSpace one = StateSpace.explore(sem, UNLIMITED, () -> false, 1);
        StateSpace many = StateSpace.explore(sem, UNLIMITED, () -> false, threads);
        assertThat(one.stateCount()).isEqualTo(177147);
        assertThat(many.helpers()).as("helpers really ran").isEqualTo(threads - 1);
        assertSameGraph(one, many);
    }

    @Test
    void aTokenRingGivesTheSameGraph() {
        BinarySemantics sem = new BinarySemantics(FiringRule.of(ScalableNets.tokenRing(12)));
        StateSpace four = StateSpace.explore(sem, UNLIMITED, () -> false, 4, 1024);
        assertThat(four.helpers()).isEqualTo(3);
        assertSameGraph(StateSpace.explore(sem, UNLIMITED, () -> false, 1), four);
    }

    @Test
    void randomNetsWithReadInhibitorAndSelfLoopArcsGiveTheSameGraph() {
        int compared = 0;
        for (long seed = 1; seed <= 60; seed++) {
            PetriNet net = BinarySemanticsTest.randomNet(seed, 40 + (int) (seed % 50), 30 + (int) (seed % 40));
            BinarySemantics sem = new BinarySemantics(FiringRule.of(net));
            Limits limits = new Limits(200_000, 1L << 30);
            StateSpace one = StateSpace.explore(sem, limits, () -> false, 1);
            // helpers early, so that nets of a few thousand states have them too
            StateSpace two = StateSpace.explore(sem, limits, () -> false, 2, 256);
            assertSameGraph(one, two);
            if (two.helpers() > 0) {
                compared++;
            }
        }
        assertThat(compared).as("nets big enough for helpers to start").isGreaterThanOrEqualTo(5);
    }

    @Test
    void aMaxStatesStopFallsOnTheSameStateWithHelpers() {
        BinarySemantics sem = new BinarySemantics(FiringRule.of(ScalableNets.philosophers(12)));
        Limits limits = new Limits(100_000, 1L << 30);
        StateSpace one = StateSpace.explore(sem, limits, () -> false, 1);
        StateSpace two = StateSpace.explore(sem, limits, () -> false, 2);
        assertThat(two.complete()).isFalse();
        assertThat(two.stopReason()).isEqualTo(one.stopReason()).contains("max-states");
        assertThat(two.expanded()).isEqualTo(one.expanded());
        assertSameGraph(one, two);
    }

    @Test
    void placeTransitionSemanticsGivesTheSameGraph() {
        PtSemantics sem = new PtSemantics(PtNet.of(ScalableNets.philosophers(9)), 2);
        StateSpace one = StateSpace.explore(sem, UNLIMITED, () -> false, 1);
        StateSpace two = StateSpace.explore(sem, UNLIMITED, () -> false, 2, 1024);
        assertThat(two.helpers()).isEqualTo(1);
        assertSameGraph(one, two);
    }

    @Test
    void aCounterOverflowFoundByAHelperStopsAtTheSameState() {
        // two unbounded counters: about 33,000 markings before one reaches the 8-bit field's limit
        PtNet net = PtNet.of(PetriNet.builder("COUNTERS").markedPlace("run").place("a").place("b")
                .transition("inc_a").arc("run", "inc_a").arc("inc_a", "run").arc("inc_a", "a")
                .transition("inc_b").arc("run", "inc_b").arc("inc_b", "run").arc("inc_b", "b").build());
        PtSemantics sem = new PtSemantics(net, 8);
        StateSpace one = StateSpace.explore(sem, UNLIMITED, () -> false, 1);
        assertThat(one.overflowState()).isGreaterThan(StateSpace.CANCEL_CHECK_INTERVAL);
        // several times: the block that overflows must not be handed to a helper before it is read
        for (int run = 0; run < 10; run++) {
            StateSpace many = StateSpace.explore(sem, UNLIMITED, () -> false, 3, 1024);
            assertThat(many.helpers()).isEqualTo(2);
            assertThat(many.overflowState()).isEqualTo(one.overflowState());
            assertThat(many.stopReason()).isEqualTo(one.stopReason()).contains("counter width");
            assertSameGraph(one, many);
        }
    }

    @Test
    void analysisReportsAreTheSameWithHelpers() {
        PetriNet net = ScalableNets.philosophers(11);
        Analyzer.Options options = Analyzer.Options.defaults();
        AnalysisReport one = Analyzer.analyzeBinary(net, options.withThreads(1));
        AnalysisReport two = Analyzer.analyzeBinary(net, options.withThreads(2));
        assertThat(two.states()).isEqualTo(one.states()).isEqualTo(177147);
        assertThat(two.edges()).isEqualTo(one.edges());
        assertThat(two.deadlocks()).isEqualTo(one.deadlocks()).isNotEmpty();
        assertThat(two.live()).isEqualTo(one.live());
        assertThat(two.deadTransitions()).isEqualTo(one.deadTransitions());
    }

    @Test
    void aFailingHelperFailsTheExplorationLoudlyAndLeavesNoThread() {
        BinarySemantics real = new BinarySemantics(FiringRule.of(ScalableNets.philosophers(11)));
        AtomicInteger calls = new AtomicInteger();
        Semantics failingHelpers = new Delegating(real) {
            @Override
            public Semantics forThread() {
                return new Delegating(real.forThread()) {
                    @Override
                    public int successors(long[] m, long[] out, int[] transitions, int at) {
                        if (calls.incrementAndGet() > 100) {
                            throw new IllegalStateException("broken semantics");
                        }
                        return super.successors(m, out, transitions, at);
                    }
                };
            }
        };
        assertThatThrownBy(() -> StateSpace.explore(failingHelpers, UNLIMITED, () -> false, 2))
                .isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("exploring thread failed").hasMessageContaining("broken semantics");
        assertNoHelperThreadLeft();
    }

    @Test
    void aCancelledParallelExplorationLeavesNoThread() {
        AtomicInteger asked = new AtomicInteger();
        AnalysisReport r = Analyzer.analyzeBinary(ScalableNets.tokenRing(16),
                // the 20th look comes after 81,920 states: helpers have started by then
                Analyzer.Options.defaults().withThreads(3).withCancel(() -> asked.incrementAndGet() >= 20));
        assertThat(r.cancelled()).isTrue();
        assertThat(r.states()).isLessThan(1L << 20);
        assertNoHelperThreadLeft();
    }

    @Test
    void threadsMustBePositive() {
        assertThatThrownBy(() -> Analyzer.Options.defaults().withThreads(0))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("threads");
    }

    private static void assertNoHelperThreadLeft() {
        List<String> left = Thread.getAllStackTraces().keySet().stream().map(Thread::getName)
                .filter(n -> n.startsWith("robograph-explorer-")).toList();
        assertThat(left).isEmpty();
    }

    static void assertSameGraph(StateSpace a, StateSpace b) {
        assertThat(b.complete()).isEqualTo(a.complete());
        assertThat(b.stateCount()).isEqualTo(a.stateCount());
        assertThat(b.expanded()).isEqualTo(a.expanded());
        assertThat(b.edgeCount()).isEqualTo(a.edgeCount());
        long[] ma = new long[a.semantics().words()];
        long[] mb = new long[ma.length];
        for (int s = 0; s < a.stateCount(); s++) {
            a.marking(s, ma);
            b.marking(s, mb);
            if (!java.util.Arrays.equals(ma, mb)) {
                throw new AssertionError("state " + s + " differs");
            }
            if (!java.util.Arrays.equals(a.pathTo(s), b.pathTo(s))) {
                throw new AssertionError("path to state " + s + " differs");
            }
        }
        for (int s = 0; s < a.expanded(); s++) {
            if (a.edgeBegin(s) != b.edgeBegin(s) || a.edgeEnd(s) != b.edgeEnd(s)) {
                throw new AssertionError("edges of state " + s + " differ");
            }
        }
        for (int e = 0; e < a.edgeCount(); e++) {
            if (a.edgeTarget(e) != b.edgeTarget(e) || a.edgeTransition(e) != b.edgeTransition(e)) {
                throw new AssertionError("edge " + e + " differs");
            }
        }
    }

    /** A semantics passing everything to another, for overriding one method. */
    private static class Delegating implements Semantics {
        private final Semantics to;

        Delegating(Semantics to) {
            this.to = to;
        }

        @Override
        public Semantics forThread() {
            return new Delegating(to.forThread());
        }

        @Override
        public int words() {
            return to.words();
        }

        @Override
        public int placeCount() {
            return to.placeCount();
        }

        @Override
        public int transitionCount() {
            return to.transitionCount();
        }

        @Override
        public void initial(long[] out) {
            to.initial(out);
        }

        @Override
        public boolean isEnabled(long[] marking, int transition) {
            return to.isEnabled(marking, transition);
        }

        @Override
        public boolean fire(long[] marking, int transition) {
            return to.fire(marking, transition);
        }

        @Override
        public int successors(long[] marking, long[] out, int[] transitions, int at) {
            return to.successors(marking, out, transitions, at);
        }

        @Override
        public long tokens(long[] marking, int place) {
            return to.tokens(marking, place);
        }

        @Override
        public boolean isEnded(long[] marking) {
            return to.isEnded(marking);
        }

        @Override
        public boolean hasEndings() {
            return to.hasEndings();
        }
    }
}
