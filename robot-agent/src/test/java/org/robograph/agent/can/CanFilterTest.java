package org.robograph.agent.can;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class CanFilterTest {

    @Test
    void maskSelectsTheComparedBits() {
        CanFilter f = CanFilter.standard(0x180, 0x780);
        assertThat(f.matches(CanFrame.standard(0x181))).isTrue();
        assertThat(f.matches(CanFrame.standard(0x1FF))).isTrue();
        assertThat(f.matches(CanFrame.standard(0x201))).isFalse();
    }

    @Test
    void standardFilterDoesNotMatchExtendedFrameWithSameLowBits() {
        assertThat(CanFilter.standard(0x123).matches(CanFrame.extended(0x123))).isFalse();
    }

    @Test
    void filterWithoutEffInMaskMatchesBothFormats() {
        CanFilter f = new CanFilter(0x123, CanFrame.MAX_STANDARD_ID);
        assertThat(f.matches(CanFrame.standard(0x123))).isTrue();
        assertThat(f.matches(CanFrame.extended(0x123))).isTrue();
    }

    @Test
    void rtrBitInMaskSelectsRemoteFramesOnly() {
        CanFilter f = new CanFilter(0x55 | CanFrame.RTR_FLAG, CanFrame.RTR_FLAG | CanFrame.EFF_FLAG | 0x7FF);
        assertThat(f.matches(CanFrame.remote(0x55, false, 0))).isTrue();
        assertThat(f.matches(CanFrame.standard(0x55))).isFalse();
    }

    @Test
    void extendedFilterMatchesExtendedFrames() {
        CanFilter f = CanFilter.extended(0x1ABC0000, 0x1FFF0000);
        assertThat(f.matches(CanFrame.extended(0x1ABC1234))).isTrue();
        assertThat(f.matches(CanFrame.extended(0x1ABD1234))).isFalse();
        assertThat(f.matches(CanFrame.standard(0x123))).isFalse();
    }

    @Test
    void invertedFilterMatchesEverythingElse() {
        CanFilter f = CanFilter.standard(0x700, 0x780).inverted();
        assertThat(f.matches(CanFrame.standard(0x701))).isFalse();
        assertThat(f.matches(CanFrame.standard(0x181))).isTrue();
    }

    @Test
    void allMatchesAnyFrame() {
        assertThat(CanFilter.ALL.matches(CanFrame.extended(0x1FFFFFFF))).isTrue();
        assertThat(CanFilter.ALL.matches(CanFrame.remote(0, false, 0))).isTrue();
    }
}
