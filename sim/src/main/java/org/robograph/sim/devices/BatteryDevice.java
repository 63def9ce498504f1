package org.robograph.sim.devices;

import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.SimRobot;
import org.robograph.sim.world.SimWorld;

/**
 * The battery monitor (node 0x05): 1 Hz status (0x185). It discharges with a base load plus a load
 * proportional to wheel speed, and charges while the robot stands within {@link #DOCK_RADIUS} of a
 * dock point of the map. Voltage follows charge linearly between 22 V (empty) and 25.2 V (full).
 */
public final class BatteryDevice extends SimDevice {
    public static final double DOCK_RADIUS = 0.3;
    /** Percent per simulated second: idle, per m/s of driving, and charging. */
    public static final double IDLE_DRAIN = 100.0 / (8 * 3600);
    public static final double DRIVE_DRAIN = 100.0 / (3 * 3600);
    public static final double CHARGE_RATE = 100.0 / 3600;

    private final SimRobot robot;
    private final java.util.List<NamedPoint> docks;
    private final Every report;
    private double percent;
    private boolean charging;
    private double lastStep = Double.NaN;

    public BatteryDevice(CanBus bus, SimWorld world, SimRobot robot, double initialPercent, double now) {
        super(DeviceNode.BATTERY, bus, now);
        this.robot = robot;
        this.docks = world.world().points(NamedPoint.Kind.DOCK);
        this.percent = initialPercent;
        this.report = new Every(1.0, now);
    }

    public double percent() {
        return percent;
    }

    public boolean charging() {
        return charging;
    }

    @Override
    protected void stepDevice(double now) {
        double dt = Double.isNaN(lastStep) ? 0 : now - lastStep;
        lastStep = now;
        charging = atDock();
        double speed = Math.abs(robot.drive().linearSpeed());
        double rate = charging ? CHARGE_RATE : -(IDLE_DRAIN + DRIVE_DRAIN * speed);
        percent = Math.max(0, Math.min(100, percent + rate * dt));
        if (report.due(now)) {
            int mv = (int) Math.round(22_000 + 3_200 * percent / 100);
            send(new DeviceMessage.BatteryStatus(mv, (int) Math.round(percent), charging));
        }
    }

    private boolean atDock() {
        for (NamedPoint p : docks) {
            if (p.position().distanceTo(robot.position()) <= DOCK_RADIUS) {
                return true;
            }
        }
        return false;
    }
}
