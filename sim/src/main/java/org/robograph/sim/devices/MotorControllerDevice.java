package org.robograph.sim.devices;

import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.agent.can.device.DeviceProtocolException;
import org.robograph.sim.kinematics.Wheel;
import org.robograph.sim.world.SimRobot;

/**
 * The motor controller (node 0x01): wheel velocity set-points (0x201) drive the simulated robot's
 * wheels, encoder counts (0x181) go out at 50 Hz, motor status (0x281) on change and at 1 Hz. Without a
 * set-point for 500 ms it stops the wheels (watchdog); while the emergency stop is pressed it ignores
 * set-points. Frames may arrive on any thread; they take effect at the next {@link #step(double)}.
 */
public final class MotorControllerDevice extends SimDevice {
    public static final double WATCHDOG = 0.5;
    public static final double ENCODER_PERIOD = 0.02;

    private final SimRobot robot;
    private final Every encoders;
    private final Every statusRepeat;
    private volatile int leftMm;
    private volatile int rightMm;
    private volatile boolean commandReceived;
    private volatile boolean emergencyStop;
    private double lastCommandAt = Double.NEGATIVE_INFINITY;
    private DeviceMessage.MotorStatus lastStatus;

    public MotorControllerDevice(CanBus bus, SimRobot robot, double now) {
        super(DeviceNode.MOTOR, bus, now);
        this.robot = robot;
        this.encoders = new Every(ENCODER_PERIOD, now);
        this.statusRepeat = new Every(1.0, now);
        bus.onReceive(this::onFrame);
    }

    private void onFrame(CanFrame frame) {
        if (frame.id() != DeviceCodec.WHEEL_VELOCITY_ID || isSilent()) {
            return;
        }
        try {
            if (DeviceCodec.decode(frame) instanceof DeviceMessage.WheelVelocityCommand c) {
                leftMm = c.leftMmPerS();
                rightMm = c.rightMmPerS();
                commandReceived = true;
            }
        } catch (DeviceProtocolException e) {
            // a malformed set-point is ignored, as a real controller would
        }
    }

    /** Set by the bumper node's emergency-stop button. */
    public void setEmergencyStop(boolean pressed) {
        emergencyStop = pressed;
    }

    @Override
    protected void stepDevice(double now) {
        if (commandReceived) {
            commandReceived = false;
            lastCommandAt = now;
        }
        if (emergencyStop || now - lastCommandAt > WATCHDOG) {
            robot.command(0, 0);
        } else {
            robot.command(leftMm / 1000.0, rightMm / 1000.0);
        }
        if (encoders.due(now)) {
            send(new DeviceMessage.EncoderCounts(robot.encoderTicks(Wheel.LEFT), robot.encoderTicks(Wheel.RIGHT)));
        }
        var status = new DeviceMessage.MotorStatus(robot.wheelStalled(Wheel.LEFT), robot.wheelStalled(Wheel.RIGHT),
                emergencyStop);
        if (statusRepeat.due(now) || !status.equals(lastStatus)) {
            send(status);
            lastStatus = status;
        }
    }
}
