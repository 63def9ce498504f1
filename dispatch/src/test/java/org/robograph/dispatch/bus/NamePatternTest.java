package org.robograph.dispatch.bus;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/** The dispatcher's scopes and the in-memory bus must match names exactly as the broker does. */
class NamePatternTest {

    @ParameterizedTest
    @CsvSource({
        "*, r1/navigator, true",
        "r1/*, r1/navigator, true",
        "r1/*, r1/a/b, true",
        "r1/*, r1, false",
        "r1/*, r2/navigator, false",
        "*/dispatch, r2/dispatch, true",
        "*/dispatch, r2/navigator, false",
        "r1/dispatch, r1/dispatch, true",
        "bad pattern!, r1/dispatch, false"
    })
    void matchesNamesLikeTheBroker(String pattern, String name, boolean expected) {
        assertThat(NamePattern.matches(pattern, name)).isEqualTo(expected);
        if (!pattern.contains(" ")) {
            assertThat(org.robograph.jipc.protocol.NamePattern.parse(pattern).matches(name)).isEqualTo(expected);
        }
    }

    @ParameterizedTest
    @CsvSource({"*, robot_pose, true", "Petri_*, Petri_Net_Status, true", "Petri_*, End_Petri_Net, false",
        "robot_pose, robot_pose, true"})
    void matchesTypesLikeTheBroker(String pattern, String type, boolean expected) {
        assertThat(NamePattern.typeMatches(pattern, type)).isEqualTo(expected);
    }

    @ParameterizedTest
    @CsvSource({"r1/dispatch, r1/*", "fleet/dispatch, fleet/*", "local, *"})
    void namespaceOfANameIsItsFirstSegment(String name, String scope) {
        assertThat(NamePattern.namespaceOf(name)).isEqualTo(scope);
    }
}
