package org.robograph.agent.can.device;

import org.robograph.agent.can.CanFrame;

/** A CAN frame does not fit the device protocol: unknown id, wrong length or a value out of range. */
public class DeviceProtocolException extends Exception {
    private final transient CanFrame frame;

    public DeviceProtocolException(CanFrame frame, String problem) {
        super(problem + " (frame " + frame + ")");
        this.frame = frame;
    }

    public CanFrame frame() {
        return frame;
    }
}
