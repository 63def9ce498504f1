package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;

/** The standard library's nets under the dispatcher's semantics, with sub-net calls checked against the library. */
class LibraryNetsTest {
    private static final NetLibrary LIBRARY = NetLibrary.builtIn();

    static Stream<String> names() {
        return LIBRARY.names().stream();
    }

    @ParameterizedTest
    @MethodSource("names")
    void libraryNetAlwaysEndsProperlyAndItsWitnessesReplay(String name) {
        PetriNet net = LIBRARY.find(name).orElseThrow();
        AnalysisReport r = Analyzer.analyzeBinary(net, Analyzer.Options.defaults().withLibrary(LIBRARY::find));
        assertThat(r.complete()).isTrue();
        assertThat(r.safe()).contains(true);
        assertThat(r.subnetProblems()).isEmpty();
        assertThat(r.deadlocks()).isEmpty();
        assertThat(r.deadTransitions()).contains(java.util.List.of());
        assertThat(r.properEndingAlwaysReachable()).contains(true);
        for (Race race : r.races()) {
            ScalableNetsTest.assertWitness(net, race.witness());
        }
        InvariantCheck.assertConstantOverReachableMarkings(PtNet.of(net), r.pInvariants());
    }

    @ParameterizedTest
    @MethodSource("names")
    void libraryNetSurvivesAPnmlRoundTrip(String name) {
        PetriNet net = LIBRARY.find(name).orElseThrow();
        String pnml = org.robograph.nets.pnml.PnmlWriter.write(net);
        PetriNet back = org.robograph.nets.pnml.PnmlReader.read(
                new java.io.ByteArrayInputStream(pnml.getBytes(java.nio.charset.StandardCharsets.UTF_8)), name)
                .toPetriNet();
        assertThat(withoutArcIds(back)).isEqualTo(withoutArcIds(net));
    }

    private static PetriNet withoutArcIds(PetriNet n) {
        return new PetriNet(n.name(), n.description(), n.parameters(), n.variables(), n.places(), n.transitions(),
                n.arcs().stream().map(a -> new org.robograph.nets.model.Arc(java.util.Optional.empty(), a.from(), a.to(),
                        a.kind(), a.points())).toList());
    }
}
