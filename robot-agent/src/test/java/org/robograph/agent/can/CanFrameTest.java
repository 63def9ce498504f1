package org.robograph.agent.can;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class CanFrameTest {

    @Test
    void standardFrameKeepsIdAndData() {
        CanFrame f = CanFrame.standard(0x123, (byte) 1, (byte) 0xF1);
        assertThat(f.id()).isEqualTo(0x123);
        assertThat(f.extended()).isFalse();
        assertThat(f.length()).isEqualTo(2);
        assertThat(f.dataByte(1)).isEqualTo(0xF1);
        assertThat(f.kernelId()).isEqualTo(0x123);
        assertThat(f).hasToString("123#01F1");
    }

    @Test
    void extendedFrameSetsEffFlagInKernelId() {
        CanFrame f = CanFrame.extended(0x1AAAAAAA);
        assertThat(f.kernelId()).isEqualTo(0x1AAAAAAA | CanFrame.EFF_FLAG);
        assertThat(f).hasToString("1AAAAAAA#");
    }

    @Test
    void remoteFrameCarriesLengthButNoData() {
        CanFrame f = CanFrame.remote(0x7FF, false, 4);
        assertThat(f.length()).isEqualTo(4);
        assertThat(f.data()).isEmpty();
        assertThat(f.kernelId()).isEqualTo(0x7FF | CanFrame.RTR_FLAG);
        assertThat(f).hasToString("7FF#R4");
    }

    @Test
    void standardIdAbove11BitsIsRejected() {
        assertThatThrownBy(() -> CanFrame.standard(0x800))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessage("CAN id 0x800 out of range for a 11-bit standard frame (0x0..0x7FF)");
    }

    @Test
    void extendedIdAbove29BitsIsRejected() {
        assertThatThrownBy(() -> CanFrame.extended(0x2000_0000))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("29-bit extended");
    }

    @Test
    void moreThanEightDataBytesAreRejected() {
        assertThatThrownBy(() -> CanFrame.standard(1, new byte[9]))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("9 bytes exceeds the classic CAN maximum of 8");
    }

    @Test
    void remoteFrameWithDataIsRejected() {
        assertThatThrownBy(() -> new CanFrame(1, false, true, 1, new byte[1]))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("carries no data");
    }

    @Test
    void dataIsCopiedInAndOut() {
        byte[] data = {1, 2};
        CanFrame f = CanFrame.standard(1, data);
        data[0] = 9;
        f.data()[1] = 9;
        assertThat(f.data()).containsExactly(1, 2);
    }

    @Test
    void framesWithEqualContentAreEqual() {
        assertThat(CanFrame.standard(5, (byte) 1)).isEqualTo(CanFrame.standard(5, (byte) 1))
                .hasSameHashCodeAs(CanFrame.standard(5, (byte) 1))
                .isNotEqualTo(CanFrame.extended(5, (byte) 1));
    }

    @Test
    void kernelWordRoundTrips() {
        CanFrame f = CanFrame.extended(0x1234567, (byte) 7);
        assertThat(CanFrame.fromKernel(f.kernelId(), 1, new byte[] {7, 0, 0, 0, 0, 0, 0, 0})).isEqualTo(f);
        assertThat(CanFrame.fromKernel(0x7FF | CanFrame.RTR_FLAG, 3, new byte[8])).isEqualTo(CanFrame.remote(0x7FF, false, 3));
    }

    @Test
    void kernelErrorFrameIsRejected() {
        assertThatThrownBy(() -> CanFrame.fromKernel(CanFrame.ERR_FLAG | 4, 8, new byte[8]))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("error frame");
    }
}
