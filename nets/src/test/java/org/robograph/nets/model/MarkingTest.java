package org.robograph.nets.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class MarkingTest {

    @Test
    void withAndWithoutLeaveTheOriginalUnchanged() {
        Marking empty = Marking.empty(70);
        Marking one = empty.with(65);
        assertThat(empty.isEmpty()).isTrue();
        assertThat(one.isMarked(65)).isTrue();
        assertThat(one.without(65)).isEqualTo(empty);
    }

    @Test
    void equalMarkingsHaveEqualHashes() {
        assertThat(Marking.of(10, 1, 3)).isEqualTo(Marking.of(10, 3, 1)).hasSameHashCodeAs(Marking.of(10, 1, 3));
        assertThat(Marking.of(10, 1)).isNotEqualTo(Marking.of(11, 1));
    }

    @Test
    void listsMarkedPlacesAscending() {
        assertThat(Marking.of(200, 150, 2, 64).marked().toArray()).containsExactly(2, 64, 150);
        assertThat(Marking.of(200, 150, 2, 64).count()).isEqualTo(3);
    }

    @Test
    void refusesIndexesOutsideThePlaces() {
        assertThatThrownBy(() -> Marking.empty(3).with(3)).isInstanceOf(IndexOutOfBoundsException.class);
        assertThatThrownBy(() -> Marking.fromWords(3, new long[] {8})).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void wordsRoundTrip() {
        Marking m = Marking.of(100, 0, 63, 64, 99);
        assertThat(Marking.fromWords(100, m.toWords())).isEqualTo(m);
    }
}
