package org.robograph.agent.can.device;

import java.util.Arrays;
import java.util.Optional;

/** The nodes on the robot's CAN bus and their 7-bit node ids (docs/device-protocol.md). */
public enum DeviceNode {
    MOTOR(0x01),
    SONAR(0x02),
    BUMPER(0x03),
    HEAD(0x04),
    BATTERY(0x05),
    /** The agent (base server) itself; it sends commands and a heartbeat. */
    AGENT(0x10);

    private final int id;

    DeviceNode(int id) {
        this.id = id;
    }

    public int id() {
        return id;
    }

    public static Optional<DeviceNode> byId(int id) {
        return Arrays.stream(values()).filter(n -> n.id == id).findFirst();
    }
}
