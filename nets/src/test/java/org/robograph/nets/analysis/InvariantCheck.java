package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;

/** Test helper: every P-invariant's weighted token sum is the same in all reachable markings. */
final class InvariantCheck {
    private InvariantCheck() {
    }

    static void assertConstantOverReachableMarkings(PtNet net, List<Map<String, Long>> invariants) {
        PtSemantics sem = new PtSemantics(net, 16);
        StateSpace g = StateSpace.explore(sem, Limits.DEFAULT);
        assertThat(g.complete()).isTrue();
        long[] m = new long[sem.words()];
        for (Map<String, Long> y : invariants) {
            long expected = -1;
            for (int s = 0; s < g.stateCount(); s++) {
                g.marking(s, m);
                long sum = 0;
                for (Map.Entry<String, Long> e : y.entrySet()) {
                    sum += e.getValue() * sem.tokens(m, net.placeIndex(e.getKey()));
                }
                if (s == 0) {
                    expected = sum;
                }
                assertThat(sum).as("invariant %s in state %d", y, s).isEqualTo(expected);
            }
        }
    }
}
