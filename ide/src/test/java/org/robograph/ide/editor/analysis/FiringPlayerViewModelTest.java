package org.robograph.ide.editor.analysis;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import org.junit.jupiter.api.Test;

class FiringPlayerViewModelTest {
    final List<Set<String>> shown = new ArrayList<>();
    final List<Optional<String>> fired = new ArrayList<>();
    int hidden;
    final FiringPlayerViewModel player = new FiringPlayerViewModel((m, t) -> {
        shown.add(m);
        fired.add(t);
    }, () -> hidden++);

    @Test
    void steppingForwardAndBackShowsTheMarkingOfEachStep() {
        player.load(TypicalNets.stuck(), List.of("t1", "t2"));
        assertThat(player.currentMarking()).containsExactly("a");

        player.forward();
        assertThat(player.currentMarking()).containsExactly("b");
        assertThat(fired.get(fired.size() - 1)).contains("t1");
        player.forward();
        assertThat(player.currentMarking()).containsExactly("c");
        player.forward();
        assertThat(player.positionProperty().get()).isEqualTo(2);
        player.back();
        assertThat(player.currentMarking()).containsExactly("b");
        assertThat(player.positionTextProperty().get()).isEqualTo("Step 1 / 2: fired t1");
        player.first();
        assertThat(shown.get(shown.size() - 1)).containsExactly("a");
        assertThat(fired.get(fired.size() - 1)).isEmpty();
    }

    @Test
    void playingAdvancesOneStepPerTickAndStopsAtTheEnd() {
        player.load(TypicalNets.stuck(), List.of("t1", "t2"));

        player.play();
        player.tick();
        assertThat(player.positionProperty().get()).isEqualTo(1);
        assertThat(player.playingProperty().get()).isTrue();
        player.tick();
        assertThat(player.playingProperty().get()).isFalse();
        player.tick();

        assertThat(player.positionProperty().get()).isEqualTo(2);
        assertThat(player.currentMarking()).containsExactly("c");
    }

    @Test
    void pauseStopsTicks() {
        player.load(TypicalNets.stuck(), List.of("t1", "t2"));
        player.play();

        player.pause();
        player.tick();

        assertThat(player.positionProperty().get()).isZero();
    }

    @Test
    void sequenceThatIsNotEnabledIsRefused() {
        assertThatThrownBy(() -> player.load(TypicalNets.stuck(), List.of("t2")))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("t2");
    }

    @Test
    void clearingHidesTheOverlay() {
        player.load(TypicalNets.stuck(), List.of("t1"));

        player.clear();

        assertThat(hidden).isEqualTo(1);
        assertThat(player.loadedProperty().get()).isFalse();
    }
}
