package org.robograph.agent.can.device;

import java.util.Arrays;

/**
 * The messages of the robot's device protocol, one record per CAN message. Units are in the
 * names; ranges are checked on construction. {@link DeviceCodec} maps them to and from frames.
 */
public sealed interface DeviceMessage {

    /** Agent to motor controller, 0x201: wheel velocity set-points, mm/s, int16 each. */
    record WheelVelocityCommand(int leftMmPerS, int rightMmPerS) implements DeviceMessage {
        public WheelVelocityCommand {
            checkInt16("leftMmPerS", leftMmPerS);
            checkInt16("rightMmPerS", rightMmPerS);
        }
    }

    /** Motor controller, 0x181: cumulative encoder counts since power-up, ticks, int32 each (wrapping). */
    record EncoderCounts(int leftTicks, int rightTicks) implements DeviceMessage {
    }

    /** Motor controller, 0x281: fault flags. */
    record MotorStatus(boolean leftStalled, boolean rightStalled, boolean emergencyStopped) implements DeviceMessage {
    }

    /** Sonar node, 0x182: up to three ranges starting at sensor {@code firstSensor}, mm, uint16; {@link #NO_ECHO} for none. */
    record SonarRanges(int firstSensor, int[] rangesMm) implements DeviceMessage {
        public static final int NO_ECHO = 0xFFFF;

        public SonarRanges {
            checkRange("firstSensor", firstSensor, 0, 255);
            if (rangesMm.length < 1 || rangesMm.length > 3) {
                throw new IllegalArgumentException("a sonar frame carries 1 to 3 ranges, got " + rangesMm.length);
            }
            for (int r : rangesMm) {
                checkRange("range", r, 0, 0xFFFF);
            }
            rangesMm = rangesMm.clone();
        }

        @Override
        public int[] rangesMm() {
            return rangesMm.clone();
        }

        @Override
        public boolean equals(Object o) {
            return o instanceof SonarRanges s && s.firstSensor == firstSensor && Arrays.equals(s.rangesMm, rangesMm);
        }

        @Override
        public int hashCode() {
            return 31 * firstSensor + Arrays.hashCode(rangesMm);
        }

        @Override
        public String toString() {
            return "SonarRanges[firstSensor=" + firstSensor + ", rangesMm=" + Arrays.toString(rangesMm) + "]";
        }
    }

    /** Bumper node, 0x183: bit i set when bumper i is pressed (0 front, 1 right, 2 rear, 3 left), and the emergency stop. */
    record BumperState(int pressedMask, boolean emergencyStop) implements DeviceMessage {
        public BumperState {
            checkRange("pressedMask", pressedMask, 0, 0xFFFF);
        }

        public boolean pressed(int bumper) {
            return (pressedMask & (1 << bumper)) != 0;
        }
    }

    /** Agent to head, 0x204: pan and tilt targets, centidegrees, int16 each. */
    record HeadCommand(int panCentideg, int tiltCentideg) implements DeviceMessage {
        public HeadCommand {
            checkInt16("panCentideg", panCentideg);
            checkInt16("tiltCentideg", tiltCentideg);
        }
    }

    /** Head, 0x184: actual pan and tilt, centidegrees, and whether it is still moving. */
    record HeadPosition(int panCentideg, int tiltCentideg, boolean moving) implements DeviceMessage {
        public HeadPosition {
            checkInt16("panCentideg", panCentideg);
            checkInt16("tiltCentideg", tiltCentideg);
        }
    }

    /** Battery node, 0x185: voltage in mV (uint16), charge 0..100 %, charging flag. */
    record BatteryStatus(int millivolts, int percent, boolean charging) implements DeviceMessage {
        public BatteryStatus {
            checkRange("millivolts", millivolts, 0, 0xFFFF);
            checkRange("percent", percent, 0, 100);
        }
    }

    /** Every node, 0x700 + node id: node id, state and uptime in ms (uint32, wrapping after 49 days). */
    record Heartbeat(int nodeId, NodeState state, long uptimeMillis) implements DeviceMessage {
        public Heartbeat {
            checkRange("nodeId", nodeId, 1, 0x7F);
            checkRange("uptimeMillis", uptimeMillis, 0, 0xFFFF_FFFFL);
        }
    }

    /** Node state carried by the heartbeat (byte values as in CANopen NMT). */
    enum NodeState {
        BOOT(0x00), STOPPED(0x04), OPERATIONAL(0x05), PRE_OPERATIONAL(0x7F), FAULT(0x80);

        private final int code;

        NodeState(int code) {
            this.code = code;
        }

        public int code() {
            return code;
        }
    }

    private static void checkInt16(String name, int v) {
        checkRange(name, v, Short.MIN_VALUE, Short.MAX_VALUE);
    }

    private static void checkRange(String name, long v, long min, long max) {
        if (v < min || v > max) {
            throw new IllegalArgumentException(name + " " + v + " out of range " + min + ".." + max);
        }
    }
}
