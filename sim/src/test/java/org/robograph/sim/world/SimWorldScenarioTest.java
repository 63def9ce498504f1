package org.robograph.sim.world;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.robograph.sim.kinematics.DriveLimits;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.kinematics.Wheel;

/** Scenarios: build a world, step N times at 100 Hz, assert the outcome. */
class SimWorldScenarioTest {
    private static final double DT = 0.01;

    private static SimWorld corridorWithWallAt(double x) throws Exception {
        return new SimWorld(new WorldReader().readString("""
                name: box
                size: [10, 4]
                walls:
                  - rect: [[0, 0], [10, 4]]
                  - segment: [[%s, 0], [%s, 4]]
                """.formatted(x, x), "box.yaml"));
    }

    @Test
    void drivingStraightIntoAWallStopsAtTheWallWithTheFrontBumperPressed() throws Exception {
        SimWorld world = corridorWithWallAt(5);
        SimRobot r = world.addRobot("r1", new Pose(1, 2, 0));
        r.command(0.5, 0.5);
        world.run(20, DT);
        assertThat(r.pose().x()).isCloseTo(5 - 0.25, within(0.001));
        assertThat(r.pose().y()).isCloseTo(2, within(1e-9));
        assertThat(r.bumperMask()).isEqualTo(1 << SimRobot.BUMPER_FRONT);
        assertThat(r.drive().linearSpeed()).isZero();
        assertThat(r.wheelStalled(Wheel.LEFT)).isTrue();
    }

    @Test
    void reversingAwayFromTheWallReleasesTheBumper() throws Exception {
        SimWorld world = corridorWithWallAt(5);
        SimRobot r = world.addRobot("r1", new Pose(4, 2, 0));
        r.command(0.5, 0.5);
        world.run(5, DT);
        r.command(-0.3, -0.3);
        world.run(1, DT);
        assertThat(r.bumperPressed()).isFalse();
        assertThat(r.pose().x()).isLessThan(4.75);
    }

    @Test
    void backingIntoAWallPressesTheRearBumper() throws Exception {
        SimWorld world = corridorWithWallAt(5);
        SimRobot r = world.addRobot("r1", new Pose(4, 2, Math.PI));
        r.command(-0.5, -0.5);
        world.run(5, DT);
        assertThat(r.bumperMask()).isEqualTo(1 << SimRobot.BUMPER_REAR);
    }

    @Test
    void robotCommandedThroughACentredDoorPassesWithoutCollision() throws Exception {
        World office = new WorldReader().readResource("worlds/office.yaml");
        SimWorld world = new SimWorld(new World(office.name(), office.width(), office.height(), office.walls(),
                office.doors(), office.points(), java.util.List.of()));
        Door door = office.door("door_b").orElseThrow();
        SimRobot r = world.addRobot("r1", new Pose(door.center().x(), 6, Math.PI / 2));
        r.command(0.5, 0.5);
        world.run(6, DT);
        assertThat(r.collisions()).isZero();
        assertThat(r.pose().y()).isGreaterThan(8.5);
    }

    @Test
    void robotOffCentreByMoreThanTheDoorsSlackHitsTheFrame() throws Exception {
        World office = new WorldReader().readResource("worlds/office.yaml");
        SimWorld world = new SimWorld(new World(office.name(), office.width(), office.height(), office.walls(),
                office.doors(), office.points(), java.util.List.of()));
        Door door = office.door("door_b").orElseThrow();
        SimRobot r = world.addRobot("r1", new Pose(door.center().x() + 0.15, 6, Math.PI / 2));
        r.command(0.5, 0.5);
        world.run(6, DT);
        assertThat(r.collisions()).isPositive();
        assertThat(r.pose().y()).isLessThan(7);
    }

    @Test
    void wheelAccelerationNeverExceedsTheLimit() throws Exception {
        SimWorld world = corridorWithWallAt(9.9);
        DriveLimits limits = new DriveLimits(0.4, 0.8, 0.5);
        SimRobot r = world.addRobot("r1", new Pose(1, 2, 0), 0.25, limits);
        r.command(0.8, -0.8);
        double prevL = 0;
        double prevR = 0;
        for (int i = 0; i < 500; i++) {
            if (i == 150) {
                r.command(-0.8, 0.8);
            }
            world.step(DT);
            double l = r.drive().speed(Wheel.LEFT);
            double rr = r.drive().speed(Wheel.RIGHT);
            assertThat(Math.abs(l - prevL)).isLessThanOrEqualTo(0.5 * DT + 1e-12);
            assertThat(Math.abs(rr - prevR)).isLessThanOrEqualTo(0.5 * DT + 1e-12);
            assertThat(Math.abs(l)).isLessThanOrEqualTo(0.8);
            prevL = l;
            prevR = rr;
        }
        assertThat(prevL).isCloseTo(-0.8, within(1e-9));
    }

    @Test
    void stalledWheelMakesTheRobotTurnAboutItAndReportsTheStall() throws Exception {
        SimWorld world = new SimWorld(new World("open", 20, 20, java.util.List.of(), java.util.List.of(), java.util.List.of(), java.util.List.of()));
        SimRobot r = world.addRobot("r1", new Pose(10, 10, 0));
        r.stallWheel(Wheel.LEFT, true);
        r.command(0.4, 0.4);
        world.run(2, DT);
        assertThat(r.wheelStalled(Wheel.LEFT)).isTrue();
        assertThat(r.wheelStalled(Wheel.RIGHT)).isFalse();
        assertThat(r.encoderTicks(Wheel.LEFT)).isZero();
        assertThat(r.encoderTicks(Wheel.RIGHT)).isPositive();
        assertThat(r.pose().heading()).isPositive();
        // the stalled left wheel is the pivot: its contact point stays put
        double lx = r.pose().x() + 0.2 * Math.cos(r.pose().heading() + Math.PI / 2);
        double ly = r.pose().y() + 0.2 * Math.sin(r.pose().heading() + Math.PI / 2);
        assertThat(lx).isCloseTo(10, within(1e-9));
        assertThat(ly).isCloseTo(10.2, within(1e-9));
    }

    @Test
    void obstacleAppearingOnThePathStopsTheRobot() throws Exception {
        SimWorld world = corridorWithWallAt(9.9);
        SimRobot r = world.addRobot("r1", new Pose(1, 2, 0));
        world.addObstacle(new Vec2(4, 2), 0.2);
        r.command(0.5, 0.5);
        world.run(10, DT);
        assertThat(r.pose().x()).isCloseTo(4 - 0.45, within(0.001));
        assertThat(r.bumperPressed()).isTrue();
    }

    @Test
    void encodersCountWheelTravel() throws Exception {
        SimWorld world = corridorWithWallAt(9.9);
        SimRobot r = world.addRobot("r1", new Pose(1, 2, 0));
        r.command(0.5, 0.5);
        world.run(4, DT);
        double travelled = r.pose().x() - 1;
        assertThat(r.encoderTicks(Wheel.LEFT)).isCloseTo((int) Math.round(travelled * SimRobot.TICKS_PER_METRE), within(1));
    }

    @Test
    void peopleFollowTheirScripts() throws Exception {
        SimWorld world = new SimWorld(new WorldReader().readResource("worlds/office.yaml"));
        world.run(6, DT);
        SimWorld.ActorState alice = world.actors().stream().filter(a -> a.name().equals("alice")).findFirst().orElseThrow();
        assertThat(alice.position().x()).isCloseTo(12, within(1e-6));
        world.run(24, DT);
        assertThat(world.actors().get(0).position().x()).isCloseTo(12, within(1e-6));
    }

    @Test
    void sameCommandsGiveTheSamePoseEveryRun() throws Exception {
        Pose[] end = new Pose[2];
        for (int k = 0; k < 2; k++) {
            SimWorld world = new SimWorld(new WorldReader().readResource("worlds/office.yaml"));
            SimRobot r = world.addRobotAt("r1", "dock");
            r.commandVelocity(0.4, 0.3);
            world.run(30, DT);
            end[k] = r.pose();
        }
        assertThat(end[0]).isEqualTo(end[1]);
    }
}
