package org.robograph.sim.devices;

import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.sim.world.SimRobot;

/**
 * The bumpers and the emergency-stop button (node 0x03): bumper state (0x183) on change and at
 * 10 Hz. Pressing the emergency stop also stops the motor controller, as the relay does.
 */
public final class BumperDevice extends SimDevice {
    private final SimRobot robot;
    private final MotorControllerDevice motor;
    private final Every repeat;
    private volatile boolean emergencyStop;
    private DeviceMessage.BumperState last;

    public BumperDevice(CanBus bus, SimRobot robot, MotorControllerDevice motor, double now) {
        super(DeviceNode.BUMPER, bus, now);
        this.robot = robot;
        this.motor = motor;
        this.repeat = new Every(0.1, now);
    }

    /** Fault injection / operator: presses or releases the emergency stop. */
    public void setEmergencyStop(boolean pressed) {
        emergencyStop = pressed;
        motor.setEmergencyStop(pressed);
    }

    @Override
    protected void stepDevice(double now) {
        var state = new DeviceMessage.BumperState(robot.bumperMask() & 0xF, emergencyStop);
        if (repeat.due(now) || !state.equals(last)) {
            send(state);
            last = state;
        }
    }
}
