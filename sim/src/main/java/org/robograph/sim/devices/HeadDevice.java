package org.robograph.sim.devices;

import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.agent.can.device.DeviceProtocolException;

/**
 * The pan/tilt head (node 0x04): head commands (0x204) set targets, the axes move at
 * {@link #SPEED_DEG_PER_S} within their limits, the position (0x184) goes out at 10 Hz.
 */
public final class HeadDevice extends SimDevice {
    public static final double SPEED_DEG_PER_S = 90;
    public static final double PAN_LIMIT_DEG = 150;
    public static final double TILT_LIMIT_DEG = 30;

    private final Every report;
    private volatile double panTarget;
    private volatile double tiltTarget;
    private volatile double pan;
    private volatile double tilt;
    private double lastStep = Double.NaN;

    public HeadDevice(CanBus bus, double now) {
        super(DeviceNode.HEAD, bus, now);
        this.report = new Every(0.1, now);
        bus.onReceive(this::onFrame);
    }

    private void onFrame(CanFrame frame) {
        if (frame.id() != DeviceCodec.HEAD_COMMAND_ID || isSilent()) {
            return;
        }
        try {
            if (DeviceCodec.decode(frame) instanceof DeviceMessage.HeadCommand c) {
                panTarget = clamp(c.panCentideg() / 100.0, PAN_LIMIT_DEG);
                tiltTarget = clamp(c.tiltCentideg() / 100.0, TILT_LIMIT_DEG);
            }
        } catch (DeviceProtocolException e) {
            // ignored, as a real node would
        }
    }

    /** Current pan, degrees, + = left. */
    public double panDegrees() {
        return pan;
    }

    public double tiltDegrees() {
        return tilt;
    }

    private boolean moving() {
        return Math.abs(pan - panTarget) > 1e-6 || Math.abs(tilt - tiltTarget) > 1e-6;
    }

    @Override
    protected void stepDevice(double now) {
        double dt = Double.isNaN(lastStep) ? 0 : now - lastStep;
        lastStep = now;
        double d = SPEED_DEG_PER_S * dt;
        pan = approach(pan, panTarget, d);
        tilt = approach(tilt, tiltTarget, d);
        if (report.due(now)) {
            send(new DeviceMessage.HeadPosition((int) Math.round(pan * 100), (int) Math.round(tilt * 100), moving()));
        }
    }

    private static double approach(double v, double target, double d) {
        return v < target ? Math.min(target, v + d) : Math.max(target, v - d);
    }

    private static double clamp(double v, double limit) {
        return Math.max(-limit, Math.min(limit, v));
    }
}
