package org.robograph.agent.can;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import org.junit.jupiter.api.Test;

/** The structure layouts against the kernel ABI (linux/can.h, x86-64 and aarch64), without a kernel. */
class LinuxCanLayoutTest {

    @Test
    void canFrameIs16BytesWithDataAtOffset8() {
        LinuxCan.CanFrameStruct s = new LinuxCan.CanFrameStruct();
        assertThat(s.size()).isEqualTo(16).isEqualTo(LinuxCan.CAN_MTU);
        assertThat(s.offsetOf("can_id")).isZero();
        assertThat(s.offsetOf("len")).isEqualTo(4);
        assertThat(s.offsetOf("__pad")).isEqualTo(5);
        assertThat(s.offsetOf("__res0")).isEqualTo(6);
        assertThat(s.offsetOf("len8_dlc")).isEqualTo(7);
        assertThat(s.offsetOf("data")).isEqualTo(8);
    }

    @Test
    void sockaddrCanIs24BytesWithIfindexAt4AndAddressAt8() {
        LinuxCan.SockaddrCan s = new LinuxCan.SockaddrCan();
        assertThat(s.size()).isEqualTo(24).isEqualTo(LinuxCan.SOCKADDR_CAN_SIZE);
        assertThat(s.offsetOf("can_family")).isZero();
        assertThat(s.offsetOf("can_ifindex")).isEqualTo(4);
        assertThat(s.offsetOf("rx_id")).isEqualTo(8);
        assertThat(s.offsetOf("tx_id")).isEqualTo(12);
    }

    @Test
    void canFilterIsTwoWords() {
        LinuxCan.CanFilterStruct s = new LinuxCan.CanFilterStruct();
        assertThat(s.size()).isEqualTo(8).isEqualTo(LinuxCan.CAN_FILTER_SIZE);
        assertThat(s.offsetOf("can_mask")).isEqualTo(4);
    }

    @Test
    void pollfdIsEightBytes() {
        LinuxCan.PollFd s = new LinuxCan.PollFd();
        assertThat(s.size()).isEqualTo(8);
        assertThat(s.offsetOf("events")).isEqualTo(4);
        assertThat(s.offsetOf("revents")).isEqualTo(6);
    }

    @Test
    void encodedFrameMatchesTheStructureWrittenByJna() {
        CanFrame frame = CanFrame.extended(0x1ABCDEF0, (byte) 0x11, (byte) 0x22, (byte) 0x33);
        LinuxCan.CanFrameStruct s = new LinuxCan.CanFrameStruct();
        s.can_id = frame.kernelId();
        s.len = 3;
        s.data[0] = 0x11;
        s.data[1] = 0x22;
        s.data[2] = 0x33;
        s.write();
        assertThat(LinuxCan.encode(frame)).containsExactly(s.getPointer().getByteArray(0, 16));
    }

    @Test
    void encodingPutsFlagsInTheIdWordInNativeOrder() {
        byte[] bytes = LinuxCan.encode(CanFrame.remote(0x123, false, 2));
        assertThat(ByteBuffer.wrap(bytes).order(ByteOrder.nativeOrder()).getInt()).isEqualTo(0x123 | CanFrame.RTR_FLAG);
        assertThat(bytes[4]).isEqualTo((byte) 2);
    }

    @Test
    void decodingReversesEncoding() {
        CanFrame frame = CanFrame.standard(0x7FF, new byte[] {1, 2, 3, 4, 5, 6, 7, 8});
        assertThat(LinuxCan.decode(LinuxCan.encode(frame))).isEqualTo(frame);
    }
}
