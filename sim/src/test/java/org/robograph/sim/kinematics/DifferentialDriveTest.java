package org.robograph.sim.kinematics;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class DifferentialDriveTest {
    private static final DriveLimits LIMITS = new DriveLimits(0.4, 0.8, 1.0);

    @Test
    void setPointsAreClampedToTheSpeedLimit() {
        DifferentialDrive d = new DifferentialDrive(LIMITS, new Pose(0, 0, 0));
        d.command(2, -2);
        assertThat(d.commanded(Wheel.LEFT)).isEqualTo(0.8);
        assertThat(d.commanded(Wheel.RIGHT)).isEqualTo(-0.8);
    }

    @Test
    void wheelsReachTheirSetPointAtTheAccelerationLimit() {
        DifferentialDrive d = new DifferentialDrive(LIMITS, new Pose(0, 0, 0));
        d.command(0.5, 0.5);
        for (int i = 0; i < 49; i++) {
            d.accelerate(0.01);
        }
        assertThat(d.speed(Wheel.LEFT)).isCloseTo(0.49, within(1e-9));
        d.accelerate(0.01);
        d.accelerate(0.01);
        assertThat(d.speed(Wheel.LEFT)).isEqualTo(0.5);
    }

    @Test
    void equalWheelSpeedsDriveStraight() {
        Pose p = DifferentialDrive.integrate(new Pose(1, 1, Math.PI / 2), 0.5, 0.5, 0.4, 2);
        assertThat(p.x()).isCloseTo(1, within(1e-12));
        assertThat(p.y()).isCloseTo(2, within(1e-12));
    }

    @Test
    void oppositeWheelSpeedsTurnOnTheSpot() {
        Pose p = DifferentialDrive.integrate(new Pose(1, 1, 0), -0.2, 0.2, 0.4, Math.PI / 2);
        assertThat(p.x()).isCloseTo(1, within(1e-12));
        assertThat(p.y()).isCloseTo(1, within(1e-12));
        assertThat(p.heading()).isCloseTo(Math.PI / 2, within(1e-12));
    }

    @Test
    void arcIntegrationIsExactForAFullCircle() {
        Pose p = new Pose(0, 0, 0);
        for (int i = 0; i < 1000; i++) {
            p = DifferentialDrive.integrate(p, 0.3, 0.5, 0.4, 4 * Math.PI / 1000); // w = 0.5 rad/s
        }
        assertThat(p.x()).isCloseTo(0, within(1e-9));
        assertThat(p.y()).isCloseTo(0, within(1e-9));
    }

    @Test
    void headingIsNormalised() {
        assertThat(new Pose(0, 0, 3 * Math.PI).heading()).isCloseTo(Math.PI, within(1e-12));
        assertThat(new Pose(0, 0, -Math.PI).heading()).isCloseTo(Math.PI, within(1e-12));
    }
}
