package org.robograph.sim.devices;

import java.util.List;
import org.robograph.agent.can.LoopbackCanBus;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.sim.kinematics.Wheel;
import org.robograph.sim.sensors.SonarRing;
import org.robograph.sim.world.SimRobot;
import org.robograph.sim.world.SimWorld;

/**
 * The simulated CAN devices of one robot, each a node of its own on a {@link LoopbackCanBus}
 * network, plus fault injection. Call {@link #step(double)} after every world step.
 */
public final class RobotHardware implements AutoCloseable {
    private final SimRobot robot;
    private final MotorControllerDevice motor;
    private final SonarDevice sonar;
    private final BumperDevice bumper;
    private final HeadDevice head;
    private final BatteryDevice battery;
    private final List<SimDevice> devices;

    private RobotHardware(SimWorld world, SimRobot robot, LoopbackCanBus.Network network, long seed, double now) {
        this.robot = robot;
        String p = robot.name() + "/";
        motor = new MotorControllerDevice(network.openNode(p + "motor"), robot, now);
        sonar = new SonarDevice(network.openNode(p + "sonar"), world, robot, SonarRing.standard(seed), now);
        bumper = new BumperDevice(network.openNode(p + "bumper"), robot, motor, now);
        head = new HeadDevice(network.openNode(p + "head"), now);
        battery = new BatteryDevice(network.openNode(p + "battery"), world, robot, 90, now);
        devices = List.of(motor, sonar, bumper, head, battery);
    }

    /** Puts the five device nodes of {@code robot} on {@code network}, starting at simulated time {@code now}. */
    public static RobotHardware attach(SimWorld world, SimRobot robot, LoopbackCanBus.Network network, long seed,
                                       double now) {
        return new RobotHardware(world, robot, network, seed, now);
    }

    public SimRobot robot() {
        return robot;
    }

    public List<SimDevice> devices() {
        return devices;
    }

    public SimDevice device(DeviceNode node) {
        return devices.stream().filter(d -> d.node() == node).findFirst()
                .orElseThrow(() -> new IllegalArgumentException("no simulated device " + node));
    }

    public MotorControllerDevice motor() {
        return motor;
    }

    public HeadDevice head() {
        return head;
    }

    public BatteryDevice battery() {
        return battery;
    }

    public BumperDevice bumper() {
        return bumper;
    }

    public SonarDevice sonar() {
        return sonar;
    }

    public void step(double now) {
        for (SimDevice d : devices) {
            d.step(now);
        }
    }

    /** Fault injection: the node stops sending (status and heartbeat) and ignores commands. */
    public void silence(DeviceNode node, boolean silent) {
        device(node).setSilent(silent);
    }

    /** Fault injection: a wheel stops turning. */
    public void stallWheel(Wheel wheel, boolean stalled) {
        robot.stallWheel(wheel, stalled);
    }

    @Override
    public void close() {
        devices.forEach(d -> d.bus().close());
    }
}
