package org.robograph.ide.monitor;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

class GuardPartsTest {
    private static List<String> sources(String guard) {
        return GuardParts.split(guard).stream().map(p -> p.joiner() + "|" + p.source()).toList();
    }

    @Test
    void splitsAtTopLevelAndsAndOrs() {
        assertThat(sources("msg.ok && vars.n > 3 || params.force")).containsExactly("|msg.ok", "&&|vars.n > 3",
                "|||params.force");
    }

    @Test
    void keepsBracketsAndStringsWhole() {
        assertThat(sources("(a || b) && f(c && d) && s == 'x && y' && m[\"k||\"]"))
                .containsExactly("|(a || b)", "&&|f(c && d)", "&&|s == 'x && y'", "&&|m[\"k||\"]");
    }

    @Test
    void unwrapsOneOuterPairAndReadsWordOperators() {
        assertThat(sources("(vars.a and vars.b or vars.band)")).containsExactly("|vars.a", "and|vars.b", "or|vars.band");
    }

    @Test
    void aGuardWithoutOperatorsIsOnePart() {
        assertThat(sources("  !msg.ok ")).containsExactly("|!msg.ok");
    }
}
