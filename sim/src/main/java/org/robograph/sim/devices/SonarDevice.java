package org.robograph.sim.devices;

import java.util.Arrays;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.sim.sensors.SonarRing;
import org.robograph.sim.world.SimRobot;
import org.robograph.sim.world.SimWorld;

/** The sonar ring (node 0x02): a full ring every 100 ms as frames of three ranges (0x182), mm. */
public final class SonarDevice extends SimDevice {
    public static final double PERIOD = 0.1;

    private final SimWorld world;
    private final SimRobot robot;
    private final SonarRing ring;
    private final Every scan;

    public SonarDevice(CanBus bus, SimWorld world, SimRobot robot, SonarRing ring, double now) {
        super(DeviceNode.SONAR, bus, now);
        this.world = world;
        this.robot = robot;
        this.ring = ring;
        this.scan = new Every(PERIOD, now);
    }

    public SonarRing ring() {
        return ring;
    }

    @Override
    protected void stepDevice(double now) {
        if (!scan.due(now)) {
            return;
        }
        int[] mm = ring.readMillimetres(world, robot.pose());
        for (int first = 0; first < mm.length; first += 3) {
            send(new DeviceMessage.SonarRanges(first, Arrays.copyOfRange(mm, first, Math.min(mm.length, first + 3))));
        }
    }
}
