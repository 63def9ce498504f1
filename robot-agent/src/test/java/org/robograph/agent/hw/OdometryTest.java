package org.robograph.agent.hw;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.robograph.agent.can.device.DeviceMessage;

class OdometryTest {
    private final RobotGeometry g = RobotGeometry.STANDARD;

    @Test
    void straightTravelFromEqualCounts() {
        Odometry o = new Odometry(g);
        o.update(1000, 1000, 0);
        o.update(11_000, 11_000, 1);
        assertThat(o.x()).isCloseTo(1.0, within(1e-9));
        assertThat(o.y()).isCloseTo(0.0, within(1e-9));
        assertThat(o.v()).isCloseTo(1.0, within(1e-9));
    }

    @Test
    void turnOnTheSpotFromOppositeCounts() {
        Odometry o = new Odometry(g);
        o.update(0, 0, 0);
        double quarter = Math.PI / 2 * g.trackWidth() / 2 * g.ticksPerMetre();
        o.update((int) -quarter, (int) quarter, 1);
        assertThat(o.theta()).isCloseTo(Math.PI / 2, within(1e-3));
        assertThat(Math.hypot(o.x(), o.y())).isLessThan(1e-3);
    }

    @Test
    void wrappingCountersAreHarmless() {
        Odometry o = new Odometry(g);
        o.update(Integer.MAX_VALUE - 500, Integer.MAX_VALUE - 500, 0);
        o.update(Integer.MIN_VALUE + 499, Integer.MIN_VALUE + 499, 1);
        assertThat(o.x()).isCloseTo(0.1, within(1e-9));
    }

    @Test
    void wheelSetPointsKeepTheTurnWhenScaledToTheLimit() {
        DeviceMessage.WheelVelocityCommand c = BaseServer.wheelSetPoints(1.0, 2.0, g);
        assertThat(Math.max(Math.abs(c.leftMmPerS()), Math.abs(c.rightMmPerS()))).isEqualTo(800);
        assertThat(c.rightMmPerS()).isGreaterThan(c.leftMmPerS());
        assertThat(BaseServer.wheelSetPoints(0.3, 0, g)).isEqualTo(new DeviceMessage.WheelVelocityCommand(300, 300));
    }
}
