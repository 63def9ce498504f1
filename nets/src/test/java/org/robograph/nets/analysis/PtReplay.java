package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** An independent, naive P/T firing rule for replaying witnesses in tests (normal, read and inhibitor arcs). */
final class PtReplay {
    private PtReplay() {
    }

    static Map<String, Long> replay(PtNet net, List<String> sequence) {
        Map<String, Long> m = new LinkedHashMap<>();
        net.places().forEach(p -> m.put(p.id(), p.initial()));
        for (String t : sequence) {
            assertThat(enabled(net, m, t)).as("%s enabled in %s", t, m).isTrue();
            for (PtNet.Arc a : net.arcs()) {
                if (a.target().equals(t) && a.kind() == org.robograph.nets.model.ArcKind.NORMAL) {
                    m.merge(a.source(), -a.weight(), Long::sum);
                }
            }
            for (PtNet.Arc a : net.arcs()) {
                if (a.source().equals(t)) {
                    m.merge(a.target(), a.weight(), Long::sum);
                }
            }
        }
        m.values().removeIf(v -> v == 0);
        return m;
    }

    static boolean enabled(PtNet net, Map<String, Long> m, String t) {
        Map<String, Long> need = new LinkedHashMap<>();
        for (PtNet.Arc a : net.arcs()) {
            if (!a.target().equals(t)) {
                continue;
            }
            long have = m.getOrDefault(a.source(), 0L);
            switch (a.kind()) {
                case NORMAL -> need.merge(a.source(), a.weight(), Long::sum);
                case READ -> need.merge(a.source(), a.weight(), Math::max);
                case INHIBITOR -> {
                    if (have >= a.weight()) {
                        return false;
                    }
                }
            }
        }
        return need.entrySet().stream().allMatch(e -> m.getOrDefault(e.getKey(), 0L) >= e.getValue());
    }

    static boolean enabledAny(PtNet net, Map<String, Long> m) {
        return net.transitions().stream().anyMatch(t -> enabled(net, m, t.id()));
    }
}
