package org.robograph.agent.can.device;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.device.DeviceMessage.BatteryStatus;
import org.robograph.agent.can.device.DeviceMessage.BumperState;
import org.robograph.agent.can.device.DeviceMessage.EncoderCounts;
import org.robograph.agent.can.device.DeviceMessage.HeadCommand;
import org.robograph.agent.can.device.DeviceMessage.HeadPosition;
import org.robograph.agent.can.device.DeviceMessage.Heartbeat;
import org.robograph.agent.can.device.DeviceMessage.MotorStatus;
import org.robograph.agent.can.device.DeviceMessage.NodeState;
import org.robograph.agent.can.device.DeviceMessage.SonarRanges;
import org.robograph.agent.can.device.DeviceMessage.WheelVelocityCommand;

class DeviceCodecTest {

    static Stream<DeviceMessage> messages() {
        return Stream.of(
                new WheelVelocityCommand(-32768, 32767),
                new EncoderCounts(Integer.MIN_VALUE, 123_456_789),
                new MotorStatus(true, false, true),
                new SonarRanges(13, new int[] {0, 1234, SonarRanges.NO_ECHO}),
                new SonarRanges(0, new int[] {500}),
                new BumperState(0b1001, true),
                new HeadCommand(-9000, 4500),
                new HeadPosition(18000, -3000, true),
                new BatteryStatus(25_400, 87, true),
                new Heartbeat(0x7F, NodeState.OPERATIONAL, 0xFFFF_FFFFL));
    }

    @ParameterizedTest
    @MethodSource("messages")
    void everyMessageRoundTrips(DeviceMessage message) throws Exception {
        assertThat(DeviceCodec.decode(DeviceCodec.encode(message))).isEqualTo(message);
    }

    @Test
    void wheelCommandIsLittleEndianInt16OnId0x201() {
        CanFrame f = DeviceCodec.encode(new WheelVelocityCommand(500, -1));
        assertThat(f).isEqualTo(CanFrame.standard(0x201, (byte) 0xF4, (byte) 0x01, (byte) 0xFF, (byte) 0xFF));
    }

    @Test
    void heartbeatGoesOn0x700PlusNodeIdWithUptime() {
        CanFrame f = DeviceCodec.encode(new Heartbeat(DeviceNode.SONAR.id(), NodeState.OPERATIONAL, 1000));
        assertThat(f).isEqualTo(CanFrame.standard(0x702, (byte) 2, (byte) 5, (byte) 0xE8, (byte) 0x03, (byte) 0, (byte) 0));
    }

    @Test
    void wrongLengthIsRejectedNamingTheMessage() {
        assertThatThrownBy(() -> DeviceCodec.decode(CanFrame.standard(0x181, new byte[7])))
                .isInstanceOf(DeviceProtocolException.class)
                .hasMessage("encoder counts needs 8 bytes, got 7 (frame 181#00000000000000)");
    }

    @Test
    void sonarFrameWithEvenLengthIsRejected() {
        assertThatThrownBy(() -> DeviceCodec.decode(CanFrame.standard(0x182, new byte[4])))
                .isInstanceOf(DeviceProtocolException.class).hasMessageContaining("3, 5 or 7 bytes, got 4");
    }

    @Test
    void unknownIdIsRejected() {
        assertThatThrownBy(() -> DeviceCodec.decode(CanFrame.standard(0x123)))
                .isInstanceOf(DeviceProtocolException.class).hasMessageContaining("0x123 is not in the device protocol");
    }

    @Test
    void batteryPercentAbove100IsRejected() {
        assertThatThrownBy(() -> DeviceCodec.decode(CanFrame.standard(0x185, (byte) 0, (byte) 0, (byte) 101, (byte) 0)))
                .isInstanceOf(DeviceProtocolException.class).hasMessageContaining("percent 101 out of range 0..100");
    }

    @Test
    void heartbeatWhoseNodeIdDisagreesWithItsCanIdIsRejected() {
        assertThatThrownBy(() -> DeviceCodec.decode(CanFrame.standard(0x702, (byte) 3, (byte) 5, (byte) 0, (byte) 0, (byte) 0, (byte) 0)))
                .isInstanceOf(DeviceProtocolException.class).hasMessageContaining("does not match");
    }

    @Test
    void extendedFramesAreNotPartOfTheProtocol() {
        assertThatThrownBy(() -> DeviceCodec.decode(CanFrame.extended(0x181, new byte[8])))
                .isInstanceOf(DeviceProtocolException.class).hasMessageContaining("11-bit");
    }

    @Test
    void setPointOutsideInt16IsRefusedWhenBuilt() {
        assertThatThrownBy(() -> new WheelVelocityCommand(40_000, 0))
                .isInstanceOf(IllegalArgumentException.class).hasMessage("leftMmPerS 40000 out of range -32768..32767");
    }
}
