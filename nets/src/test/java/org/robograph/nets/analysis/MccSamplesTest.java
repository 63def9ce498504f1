package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.robograph.nets.pnml.PnmlReader;

/** The four Model Checking Contest models against the contest's own answers (expected.csv). */
class MccSamplesTest {

    record Expected(String model, int places, int transitions, int arcs, long states, long edges,
                    long maxTokensInPlace, long maxTokensPerMarking, boolean oneSafe, boolean deadlock,
                    boolean live, boolean quasiLive, boolean stable) {
        @Override
        public String toString() {
            return model;
        }
    }

    static Stream<Expected> models() throws IOException {
        List<String> lines = Files.readAllLines(PnmlSamples.folder().resolve("expected.csv"));
        List<String> header = List.of(lines.get(0).split(","));
        assertThat(header).containsExactly("model", "places", "transitions", "arcs", "pnml_bytes", "states", "rg_edges",
                "max_tokens_in_place", "max_tokens_per_marking", "one_safe", "deadlock_reachable", "live",
                "quasi_live", "stable_marking");
        return lines.stream().skip(1).filter(l -> !l.isBlank()).map(l -> l.split(",")).map(c -> new Expected(c[0],
                Integer.parseInt(c[1]), Integer.parseInt(c[2]), Integer.parseInt(c[3]), Long.parseLong(c[5]),
                Long.parseLong(c[6]), Long.parseLong(c[7]), Long.parseLong(c[8]), bool(c[9]), bool(c[10]),
                bool(c[11]), bool(c[12]), bool(c[13])));
    }

    private static boolean bool(String s) {
        return Boolean.parseBoolean(s.toLowerCase(java.util.Locale.ROOT));
    }

    private static final java.util.Map<String, AnalysisReport> REPORTS = new java.util.concurrent.ConcurrentHashMap<>();

    /** One analysis per model for all tests (TokenRing's 2046 T-invariants take a second). */
    private static AnalysisReport analyze(Expected e) {
        return REPORTS.computeIfAbsent(e.model(), k -> Analyzer.analyzePt(load(e), Analyzer.Options.defaults()));
    }

    private static PtNet load(Expected e) {
        Path file = PnmlSamples.folder().resolve(e.model()).resolve("model.pnml");
        return PnmlReader.read(file).net();
    }

    @ParameterizedTest
    @MethodSource("models")
    void importKeepsEveryNodeAndArc(Expected e) {
        PtNet net = load(e);
        assertThat(net.places()).hasSize(e.places());
        assertThat(net.transitions()).hasSize(e.transitions());
        assertThat(net.arcs()).hasSize(e.arcs());
    }

    @ParameterizedTest
    @MethodSource("models")
    void analysisMatchesEveryContestAnswer(Expected e) {
        AnalysisReport r = analyze(e);
        assertThat(r.complete()).isTrue();
        assertThat(r.states()).isEqualTo(e.states());
        assertThat(r.edges()).isEqualTo(e.edges());
        assertThat(r.placeBounds().values().stream().mapToLong(Long::longValue).max().orElse(0))
                .isEqualTo(e.maxTokensInPlace());
        assertThat(r.maxTokensPerMarking()).isEqualTo(e.maxTokensPerMarking());
        assertThat(r.safe()).contains(e.oneSafe());
        assertThat(r.bounded()).contains(true);
        assertThat(r.deadMarkings() > 0).isEqualTo(e.deadlock());
        assertThat(r.live()).contains(e.live());
        assertThat(r.quasiLive()).contains(e.quasiLive());
        assertThat(r.stableMarking()).contains(e.stable());
    }

    @ParameterizedTest
    @MethodSource("models")
    void deadlockWitnessesReplayToDeadMarkings(Expected e) {
        PtNet net = load(e);
        AnalysisReport r = analyze(e);
        assertThat(r.deadlocks()).hasSize((int) Math.min(Analyzer.MAX_WITNESSES, r.deadlockCount()));
        for (Witness w : r.deadlocks()) {
            var reached = PtReplay.replay(net, w.sequence());
            assertThat(reached).isEqualTo(w.marking());
            assertThat(PtReplay.enabledAny(net, reached)).isFalse();
        }
    }

    @ParameterizedTest
    @MethodSource("models")
    void placeInvariantsHoldInEveryReachableMarking(Expected e) {
        PtNet net = load(e);
        AnalysisReport r = analyze(e);
        assertThat(r.pInvariantsComplete()).isTrue();
        assertThat(r.pInvariants()).isNotEmpty();
        InvariantCheck.assertConstantOverReachableMarkings(net, r.pInvariants());
    }

    @ParameterizedTest
    @MethodSource("models")
    void transitionInvariantsAreSemiPositiveSolutionsOfCxEqualsZero(Expected e) {
        PtNet net = load(e);
        AnalysisReport r = analyze(e);
        assertThat(r.tInvariantsComplete()).isTrue();
        long[][] c = Invariants.incidence(net);
        for (java.util.Map<String, Long> x : r.tInvariants()) {
            assertThat(x.values()).allMatch(v -> v > 0);
            for (long[] row : c) {
                long sum = 0;
                for (int t = 0; t < row.length; t++) {
                    sum += row[t] * x.getOrDefault(net.transitions().get(t).id(), 0L);
                }
                assertThat(sum).isZero();
            }
        }
    }
}
