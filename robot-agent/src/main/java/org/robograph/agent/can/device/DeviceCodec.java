package org.robograph.agent.can.device;

import java.nio.ByteBuffer;
import java.nio.ByteOrder;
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

/**
 * Encodes and decodes the device protocol. Identifiers are 11 bits, CANopen style:
 * {@code function code + node id}; payloads are little-endian. See docs/device-protocol.md.
 */
public final class DeviceCodec {
    /** Status frames, device to agent (TPDO1 in CANopen terms). */
    public static final int STATUS = 0x180;
    /** Command frames, agent to device (RPDO1). */
    public static final int COMMAND = 0x200;
    /** Second status frame, device to agent (TPDO2). */
    public static final int STATUS2 = 0x280;
    /** Heartbeats, every node. */
    public static final int HEARTBEAT = 0x700;

    public static final int WHEEL_VELOCITY_ID = 0x201; // COMMAND + DeviceNode.MOTOR.id()
    public static final int ENCODER_ID = 0x181; // STATUS + DeviceNode.MOTOR.id()
    public static final int MOTOR_STATUS_ID = 0x281; // STATUS2 + DeviceNode.MOTOR.id()
    public static final int SONAR_ID = 0x182; // STATUS + DeviceNode.SONAR.id()
    public static final int BUMPER_ID = 0x183; // STATUS + DeviceNode.BUMPER.id()
    public static final int HEAD_COMMAND_ID = 0x204; // COMMAND + DeviceNode.HEAD.id()
    public static final int HEAD_POSITION_ID = 0x184; // STATUS + DeviceNode.HEAD.id()
    public static final int BATTERY_ID = 0x185; // STATUS + DeviceNode.BATTERY.id()

    private DeviceCodec() {
    }

    public static CanFrame encode(DeviceMessage message) {
        if (message instanceof WheelVelocityCommand m) {
            return frame(WHEEL_VELOCITY_ID, 4).putShort((short) m.leftMmPerS()).putShort((short) m.rightMmPerS()).build();
        } else if (message instanceof EncoderCounts m) {
            return frame(ENCODER_ID, 8).putInt(m.leftTicks()).putInt(m.rightTicks()).build();
        } else if (message instanceof MotorStatus m) {
            return frame(MOTOR_STATUS_ID, 1).put(flags(m.leftStalled(), m.rightStalled(), m.emergencyStopped())).build();
        } else if (message instanceof SonarRanges m) {
            Builder b = frame(SONAR_ID, 1 + 2 * m.rangesMm().length).put(m.firstSensor());
            for (int r : m.rangesMm()) {
                b.putShort((short) r);
            }
            return b.build();
        } else if (message instanceof BumperState m) {
            return frame(BUMPER_ID, 3).putShort((short) m.pressedMask()).put(flags(m.emergencyStop())).build();
        } else if (message instanceof HeadCommand m) {
            return frame(HEAD_COMMAND_ID, 4).putShort((short) m.panCentideg()).putShort((short) m.tiltCentideg()).build();
        } else if (message instanceof HeadPosition m) {
            return frame(HEAD_POSITION_ID, 5).putShort((short) m.panCentideg()).putShort((short) m.tiltCentideg())
                    .put(flags(m.moving())).build();
        } else if (message instanceof BatteryStatus m) {
            return frame(BATTERY_ID, 4).putShort((short) m.millivolts()).put(m.percent()).put(flags(m.charging())).build();
        } else if (message instanceof Heartbeat m) {
            return frame(HEARTBEAT + m.nodeId(), 6).put(m.nodeId()).put(m.state().code()).putInt((int) m.uptimeMillis()).build();
        }
        throw new IllegalArgumentException("unknown device message " + message);
    }

    public static DeviceMessage decode(CanFrame frame) throws DeviceProtocolException {
        if (frame.extended() || frame.remote()) {
            throw new DeviceProtocolException(frame, "the device protocol uses 11-bit data frames only");
        }
        ByteBuffer b = ByteBuffer.wrap(frame.data()).order(ByteOrder.LITTLE_ENDIAN);
        int id = frame.id();
        if (id > HEARTBEAT && id <= HEARTBEAT + 0x7F) {
            length(frame, 6, "heartbeat");
            int node = b.get() & 0xFF;
            if (node != id - HEARTBEAT) {
                throw new DeviceProtocolException(frame, "heartbeat node id " + node + " does not match CAN id node " + (id - HEARTBEAT));
            }
            int code = b.get() & 0xFF;
            NodeState state = null;
            for (NodeState s : NodeState.values()) {
                if (s.code() == code) {
                    state = s;
                }
            }
            if (state == null) {
                throw new DeviceProtocolException(frame, String.format("unknown node state 0x%02X", code));
            }
            return new Heartbeat(node, state, b.getInt() & 0xFFFF_FFFFL);
        }
        try {
            switch (id) {
                case WHEEL_VELOCITY_ID:
                    length(frame, 4, "wheel velocity command");
                    return new WheelVelocityCommand(b.getShort(), b.getShort());
                case ENCODER_ID:
                    length(frame, 8, "encoder counts");
                    return new EncoderCounts(b.getInt(), b.getInt());
                case MOTOR_STATUS_ID:
                    length(frame, 1, "motor status");
                    int f = b.get();
                    return new MotorStatus((f & 1) != 0, (f & 2) != 0, (f & 4) != 0);
                case SONAR_ID:
                    if (frame.length() != 3 && frame.length() != 5 && frame.length() != 7) {
                        throw new DeviceProtocolException(frame, "sonar ranges need 3, 5 or 7 bytes, got " + frame.length());
                    }
                    int first = b.get() & 0xFF;
                    int[] ranges = new int[(frame.length() - 1) / 2];
                    for (int i = 0; i < ranges.length; i++) {
                        ranges[i] = b.getShort() & 0xFFFF;
                    }
                    return new SonarRanges(first, ranges);
                case BUMPER_ID:
                    length(frame, 3, "bumper state");
                    return new BumperState(b.getShort() & 0xFFFF, (b.get() & 1) != 0);
                case HEAD_COMMAND_ID:
                    length(frame, 4, "head command");
                    return new HeadCommand(b.getShort(), b.getShort());
                case HEAD_POSITION_ID:
                    length(frame, 5, "head position");
                    return new HeadPosition(b.getShort(), b.getShort(), (b.get() & 1) != 0);
                case BATTERY_ID:
                    length(frame, 4, "battery status");
                    return new BatteryStatus(b.getShort() & 0xFFFF, b.get() & 0xFF, (b.get() & 1) != 0);
                default:
                    throw new DeviceProtocolException(frame, String.format("CAN id 0x%03X is not in the device protocol", id));
            }
        } catch (IllegalArgumentException e) {
            throw new DeviceProtocolException(frame, e.getMessage());
        }
    }

    private static void length(CanFrame frame, int expected, String what) throws DeviceProtocolException {
        if (frame.length() != expected) {
            throw new DeviceProtocolException(frame, what + " needs " + expected + " bytes, got " + frame.length());
        }
    }

    private static int flags(boolean... bits) {
        int f = 0;
        for (int i = 0; i < bits.length; i++) {
            f |= bits[i] ? 1 << i : 0;
        }
        return f;
    }

    private static Builder frame(int id, int length) {
        return new Builder(id, length);
    }

    private static final class Builder {
        private final int id;
        private final ByteBuffer buf;

        Builder(int id, int length) {
            this.id = id;
            this.buf = ByteBuffer.allocate(length).order(ByteOrder.LITTLE_ENDIAN);
        }

        Builder put(int v) {
            buf.put((byte) v);
            return this;
        }

        Builder putShort(short v) {
            buf.putShort(v);
            return this;
        }

        Builder putInt(int v) {
            buf.putInt(v);
            return this;
        }

        CanFrame build() {
            return CanFrame.standard(id, buf.array());
        }
    }
}
