package org.robograph.agent.nav;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class FollowPathModuleTest {

    @Test
    void poseIsCarriedForwardAlongTheLastCommand() {
        RobotPose p = FollowPathModule.predict(new RobotPose(1, 2, Math.PI / 2), new PathFollower.Command(0.5, 0), 0.4);
        assertThat(p.x()).isCloseTo(1, within(1e-9));
        assertThat(p.y()).isCloseTo(2.2, within(1e-9));
        assertThat(p.theta()).isCloseTo(Math.PI / 2, within(1e-9));
    }

    @Test
    void turningOnTheSpotTurnsThePredictedHeadingOnly() {
        RobotPose p = FollowPathModule.predict(new RobotPose(1, 2, 0), new PathFollower.Command(0, 1.5), 0.2);
        assertThat(p.x()).isEqualTo(1);
        assertThat(p.y()).isEqualTo(2);
        assertThat(p.theta()).isCloseTo(0.3, within(1e-9));
    }

    @Test
    void arcEndsOnTheCircleOfTheCommand() {
        // v = 0.5 m/s, w = 0.5 rad/s: a circle of radius 1 m; a quarter of it takes pi s
        RobotPose p = FollowPathModule.predict(new RobotPose(0, 0, 0), new PathFollower.Command(0.5, 0.5), Math.PI / 8);
        assertThat(Math.hypot(p.x(), p.y() - 1)).isCloseTo(1, within(0.01));
        assertThat(p.theta()).isCloseTo(Math.PI / 16, within(1e-9));
    }

    @Test
    void freshPoseOrStandingRobotIsNotMoved() {
        RobotPose p = new RobotPose(1, 2, 3);
        assertThat(FollowPathModule.predict(p, new PathFollower.Command(0.5, 0), 0)).isEqualTo(p);
        assertThat(FollowPathModule.predict(p, PathFollower.Command.STOP, 0.5)).isEqualTo(p);
    }
}
