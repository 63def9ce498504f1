package org.robograph.sim.devices;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.LoopbackCanBus;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.kinematics.Wheel;
import org.robograph.sim.world.SimRobot;
import org.robograph.sim.world.SimWorld;
import org.robograph.sim.world.WorldReader;

class RobotHardwareTest {
    private static final double DT = 0.01;
    private SimWorld world;
    private SimRobot robot;
    private RobotHardware hw;
    private LoopbackCanBus agent;
    private final List<DeviceMessage> received = new ArrayList<>();
    private double now;

    @BeforeEach
    void setUp() throws Exception {
        world = new SimWorld(new WorldReader().readResource("worlds/office.yaml"));
        robot = world.addRobot("r1", new Pose(4, 6, 0));
        LoopbackCanBus.Network net = LoopbackCanBus.network();
        agent = net.openNode("agent");
        agent.onReceive(f -> received.add(decode(f)));
        hw = RobotHardware.attach(world, robot, net, 1, 0);
    }

    private static DeviceMessage decode(CanFrame f) {
        try {
            return DeviceCodec.decode(f);
        } catch (Exception e) {
            throw new AssertionError(e);
        }
    }

    private void run(double seconds, boolean commanding, int leftMm, int rightMm) throws Exception {
        long n = Math.round(seconds / DT);
        for (long i = 0; i < n; i++) {
            if (commanding && i % 10 == 0) {
                agent.send(DeviceCodec.encode(new DeviceMessage.WheelVelocityCommand(leftMm, rightMm)));
            }
            hw.step(now);
            world.step(DT);
            now += DT;
        }
    }

    private <T extends DeviceMessage> List<T> of(Class<T> type) {
        return received.stream().filter(type::isInstance).map(type::cast).toList();
    }

    @Test
    void setPointsDriveTheRobotAndEncodersReportTheTravel() throws Exception {
        run(2, true, 400, 400);
        assertThat(robot.pose().x()).isGreaterThan(4.5);
        var last = of(DeviceMessage.EncoderCounts.class).get(of(DeviceMessage.EncoderCounts.class).size() - 1);
        assertThat(last.leftTicks()).isBetween(5_000, 8_000);
        assertThat(of(DeviceMessage.EncoderCounts.class)).hasSizeBetween(95, 105);
    }

    @Test
    void watchdogStopsTheWheelsWithoutSetPoints() throws Exception {
        run(1, true, 400, 400);
        run(2, false, 0, 0);
        assertThat(robot.drive().linearSpeed()).isZero();
    }

    @Test
    void emergencyStopIgnoresSetPoints() throws Exception {
        hw.bumper().setEmergencyStop(true);
        run(1, true, 400, 400);
        assertThat(robot.pose().x()).isEqualTo(4.0);
        assertThat(of(DeviceMessage.MotorStatus.class)).anyMatch(DeviceMessage.MotorStatus::emergencyStopped);
        assertThat(of(DeviceMessage.BumperState.class)).allMatch(DeviceMessage.BumperState::emergencyStop);
    }

    @Test
    void everyNodeSendsItsHeartbeatEvery250ms() throws Exception {
        run(1, false, 0, 0);
        var beats = of(DeviceMessage.Heartbeat.class);
        for (DeviceNode n : List.of(DeviceNode.MOTOR, DeviceNode.SONAR, DeviceNode.BUMPER, DeviceNode.HEAD, DeviceNode.BATTERY)) {
            assertThat(beats.stream().filter(b -> b.nodeId() == n.id()).count()).as(n.name()).isEqualTo(4);
        }
    }

    @Test
    void silentNodeSendsNothing() throws Exception {
        hw.silence(DeviceNode.SONAR, true);
        run(1, false, 0, 0);
        assertThat(of(DeviceMessage.Heartbeat.class)).noneMatch(b -> b.nodeId() == DeviceNode.SONAR.id());
        assertThat(of(DeviceMessage.SonarRanges.class)).isEmpty();
    }

    @Test
    void sonarSendsTheFullRingEvery100ms() throws Exception {
        run(1, false, 0, 0);
        var frames = of(DeviceMessage.SonarRanges.class);
        assertThat(frames).hasSize(60);
        // facing east along the corridor: the sensor at 90 degrees (index 4) sees the north wall ~0.75 m away
        assertThat(frames.get(1).rangesMm()[1]).isBetween(600, 900);
    }

    @Test
    void stalledWheelIsReportedAndTurnsTheRobot() throws Exception {
        hw.stallWheel(Wheel.LEFT, true);
        run(1, true, 300, 300);
        assertThat(of(DeviceMessage.MotorStatus.class)).anyMatch(DeviceMessage.MotorStatus::leftStalled);
        assertThat(robot.pose().heading()).isGreaterThan(0.3);
    }

    @Test
    void headMovesTowardsItsTarget() throws Exception {
        agent.send(DeviceCodec.encode(new DeviceMessage.HeadCommand(4500, 0)));
        run(0.25, false, 0, 0);
        assertThat(hw.head().panDegrees()).isBetween(20.0, 25.0);
        run(1, false, 0, 0);
        assertThat(hw.head().panDegrees()).isEqualTo(45.0);
        assertThat(of(DeviceMessage.HeadPosition.class)).last().satisfies(p -> assertThat(p.panCentideg()).isEqualTo(4500));
    }

    @Test
    void batteryChargesAtTheDockAndDrainsElsewhere() throws Exception {
        run(10, false, 0, 0);
        assertThat(hw.battery().charging()).isFalse();
        assertThat(hw.battery().percent()).isLessThan(90);
        robot.drive().teleport(new Pose(1, 6, 0));
        run(10, false, 0, 0);
        assertThat(hw.battery().charging()).isTrue();
        assertThat(of(DeviceMessage.BatteryStatus.class)).last().satisfies(b -> assertThat(b.charging()).isTrue());
    }

    @Test
    void sameCommandsGiveTheSameFramesAndPose() throws Exception {
        run(3, true, 300, 350);
        List<DeviceMessage> first = List.copyOf(received);
        var firstPose = robot.pose();
        setUp();
        received.clear();
        now = 0;
        run(3, true, 300, 350);
        assertThat(received).isEqualTo(first);
        assertThat(robot.pose()).isEqualTo(firstPose);
    }
}
