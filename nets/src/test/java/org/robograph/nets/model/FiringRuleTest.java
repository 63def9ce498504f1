package org.robograph.nets.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

/** NET-FORMAT.md "Execution", clauses 1 (enabled), 2 (firing) and 6 (end), one behaviour per test. */
class FiringRuleTest {

    private static int t(FiringRule rule, String id) {
        return rule.transitionIndex(id).orElseThrow();
    }

    private static Marking marking(FiringRule rule, String... placeIds) {
        Marking m = Marking.empty(rule.placeCount());
        for (String id : placeIds) {
            m = m.with(rule.placeIndex(id).orElseThrow());
        }
        return m;
    }

    @Test
    void transitionWithAllInputsMarkedIsEnabled() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").markedPlace("b").place("c")
                .transition("t").arc("a", "t").arc("b", "t").arc("t", "c").build());
        assertThat(rule.isEnabled(rule.initialMarking(), t(rule, "t"))).isTrue();
    }

    @Test
    void transitionWithAnUnmarkedInputIsNotEnabled() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").place("b").place("c")
                .transition("t").arc("a", "t").arc("b", "t").arc("t", "c").build());
        assertThat(rule.isEnabled(rule.initialMarking(), t(rule, "t"))).isFalse();
        assertThat(rule.blocking(rule.initialMarking(), t(rule, "t")).unmarkedInputs()).containsExactly("b");
    }

    @Test
    void readArcRequiresAMarkButDoesNotConsumeIt() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").markedPlace("r").place("c")
                .transition("t").arc("a", "t").arc("r", "t", ArcKind.READ).arc("t", "c").build());
        Marking next = rule.fire(rule.initialMarking(), t(rule, "t"));
        assertThat(rule.describe(next)).containsExactly("r", "c");
        assertThat(rule.isEnabled(marking(rule, "a"), t(rule, "t"))).isFalse();
    }

    @Test
    void readArcDoesNotReEnterItsPlace() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").markedPlace("r").place("c")
                .transition("t").arc("a", "t").arc("r", "t", ArcKind.READ).arc("t", "c").build());
        int[] entered = rule.enteredPlaces(t(rule, "t"));
        assertThat(entered).containsExactly(rule.placeIndex("c").orElseThrow());
    }

    @Test
    void inhibitorArcRequiresItsPlaceEmpty() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").place("i").place("c")
                .transition("t").arc("a", "t").arc("i", "t", ArcKind.INHIBITOR).arc("t", "c").build());
        assertThat(rule.isEnabled(marking(rule, "a"), t(rule, "t"))).isTrue();
        assertThat(rule.isEnabled(marking(rule, "a", "i"), t(rule, "t"))).isFalse();
        assertThat(rule.blocking(marking(rule, "a", "i"), t(rule, "t")).markedInhibitors()).containsExactly("i");
    }

    @Test
    void inhibitorArcDoesNotChangeItsPlace() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").place("i").place("c")
                .transition("t").arc("a", "t").arc("i", "t", ArcKind.INHIBITOR).arc("t", "c").build());
        assertThat(rule.describe(rule.fire(marking(rule, "a"), t(rule, "t")))).containsExactly("c");
    }

    @Test
    void firingIntoMarkedOutputIsBlocked() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").markedPlace("c")
                .transition("t").arc("a", "t").arc("t", "c").build());
        assertThat(rule.isEnabled(rule.initialMarking(), t(rule, "t"))).isFalse();
        assertThat(rule.blocking(rule.initialMarking(), t(rule, "t")).occupiedOutputs()).containsExactly("c");
    }

    @Test
    void selfLoopIsEnabledWithItsPlaceMarkedAndReEntersIt() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").transition("t").arc("a", "t").arc("t", "a")
                .build());
        int loop = t(rule, "t");
        assertThat(rule.isEnabled(rule.initialMarking(), loop)).isTrue();
        assertThat(rule.fire(rule.initialMarking(), loop)).isEqualTo(rule.initialMarking());
        assertThat(rule.enteredPlaces(loop)).containsExactly(0);
    }

    @Test
    void firingUnmarksInputsAndMarksOutputs() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").markedPlace("b").place("c").place("d")
                .transition("t").arc("a", "t").arc("b", "t").arc("t", "c").arc("t", "d").build());
        assertThat(rule.describe(rule.fire(rule.initialMarking(), t(rule, "t")))).containsExactly("c", "d");
    }

    @Test
    void enteredPlacesFollowDeclarationOrderNotArcOrder() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").place("b").place("c")
                .transition("t").arc("a", "t").arc("t", "c").arc("t", "b").build());
        assertThat(rule.enteredPlaces(t(rule, "t"))).containsExactly(1, 2);
    }

    @Test
    void firingADisabledTransitionIsRefusedWithItsName() {
        var rule = FiringRule.of(PetriNet.builder("n").place("a").place("b").transition("go").chain("a", "go", "b")
                .build());
        assertThatThrownBy(() -> rule.fire(rule.initialMarking(), t(rule, "go")))
                .isInstanceOf(IllegalStateException.class).hasMessageContaining("'go' is not enabled");
    }

    @Test
    void sourceTransitionWithoutInputsIsEnabledWhileItsOutputIsEmpty() {
        var rule = FiringRule.of(PetriNet.builder("n").place("a").transition("src").arc("src", "a").build());
        assertThat(rule.isEnabled(rule.initialMarking(), 0)).isTrue();
        assertThat(rule.isEnabled(rule.fire(rule.initialMarking(), 0), 0)).isFalse();
    }

    @Test
    void netWithFinalPlacesEndsWhenOnlyFinalPlacesAreMarked() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").finalPlace("end").finalPlace("alt").build());
        assertThat(rule.isEnded(marking(rule, "end"))).isTrue();
        assertThat(rule.isEnded(marking(rule, "end", "alt"))).isTrue();
        assertThat(rule.isEnded(marking(rule, "end", "a"))).isFalse();
        assertThat(rule.isEnded(marking(rule))).isFalse();
    }

    @Test
    void netWithoutFinalPlacesEndsWhenNothingIsMarked() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").build());
        assertThat(rule.isEnded(rule.initialMarking())).isFalse();
        assertThat(rule.isEnded(marking(rule))).isTrue();
    }

    @Test
    void worksAcrossWordBoundariesOfLargeNets() {
        var b = PetriNet.builder("ring").markedPlace("p0");
        int n = 130;
        for (int i = 1; i < n; i++) {
            b.place("p" + i);
        }
        for (int i = 0; i < n; i++) {
            b.transition("t" + i).arc("p" + i, "t" + i).arc("t" + i, "p" + ((i + 1) % n));
        }
        var rule = FiringRule.of(b.build());
        assertThat(rule.words()).isEqualTo(3);
        Marking m = rule.initialMarking();
        for (int i = 0; i < n; i++) {
            assertThat(rule.isEnabled(m, i)).isTrue();
            m = rule.fire(m, i);
        }
        assertThat(m).isEqualTo(rule.initialMarking());
    }

    @Test
    void markingOfAnotherNetIsRefused() {
        var rule = FiringRule.of(PetriNet.builder("n").markedPlace("a").build());
        assertThatThrownBy(() -> rule.isEnded(Marking.empty(5))).isInstanceOf(IllegalArgumentException.class);
    }
}
