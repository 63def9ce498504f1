package org.robograph.systest.robot;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.kinematics.Wheel;
import org.robograph.sim.world.Vec2;

/**
 * GO_POINT from the library on simulated robot r1 through the whole stack: dispatcher, JIPC, navigator,
 * follow_path, base server, CAN frames, simulated motor controller, kinematics, and back.
 */
@Tag("socket")
class GoPointSystemTest {
    private RobotHarness h;

    @AfterEach
    void tearDown() {
        if (h != null) {
            h.close();
        }
    }

    @Test
    void reachablePointThroughADoorEndsReachedWithTheTruePoseAtTheGoal() throws Exception {
        h = RobotHarness.start(new Pose(4, 6, 0));
        // from the corridor into room A through its 0.7 m door at (2.5, 7)
        Map<String, Object> end = h.run("GO_POINT", "go1", Map.of("x", 2.5, "y", 9.0)).get(40, TimeUnit.SECONDS);
        assertThat(end).containsEntry("status", "ok").containsEntry("result", "reached");
        Pose p = h.truePose();
        assertThat(Math.hypot(p.x() - 2.5, p.y() - 9.0)).isLessThan(0.2);
        assertThat(h.system.simulation().call(s -> s.robot(RobotHarness.ROBOT).body().collisions()).get()).isZero();
    }

    @Test
    void goPointResumedAfterAPreemptionPlansAgainAndReachesItsOwnGoal() throws Exception {
        h = RobotHarness.start(new Pose(4, 6, 0));
        var far = h.run("GO_POINT", "far", Map.of("x", 9.0, "y", 6.0), Map.of("mode", "serial", "priority", 0));
        // far is in Go (following its path) once the robot has moved towards (9, 6)
        long deadline = System.nanoTime() + 30_000_000_000L;
        while (h.truePose().x() < 4.6) {
            assertThat(System.nanoTime()).as("the robot did not start towards (9, 6)").isLessThan(deadline);
            synchronized (this) {
                wait(20);
            }
        }
        // the urgent task drives the robot into room A; the first one is suspended meanwhile
        Map<String, Object> urgent = h.run("GO_POINT", "urgent", Map.of("x", 2.5, "y", 9.0), Map.of("mode", "serial", "priority", 5))
                .get(60, TimeUnit.SECONDS);
        assertThat(urgent).containsEntry("result", "reached");
        assertThat(far.isDone()).isFalse();
        // resumed, it re-enters Go: its follow_path names (9, 6), the latest plan is urgent's, so it plans again
        Map<String, Object> end = far.get(60, TimeUnit.SECONDS);
        assertThat(end).containsEntry("status", "ok").containsEntry("result", "reached");
        Pose p = h.truePose();
        assertThat(Math.hypot(p.x() - 9.0, p.y() - 6.0)).as("true pose %s", p).isLessThan(0.3);
    }

    @Test
    void pointInsideAWallEndsNotReached() throws Exception {
        h = RobotHarness.start(new Pose(4, 6, 0));
        // (5, 9) lies on the wall between rooms A and B
        Map<String, Object> end = h.run("GO_POINT", "go2", Map.of("x", 5.0, "y", 9.0)).get(40, TimeUnit.SECONDS);
        assertThat(end).containsEntry("status", "ok").containsEntry("result", "not_reached");
    }

    @Test
    void stalledWheelEndsTimeout() throws Exception {
        h = RobotHarness.start(new Pose(4, 6, 0));
        h.system.simulation().call(s -> {
            s.robot(RobotHarness.ROBOT).hardware().stallWheel(Wheel.LEFT, true);
            return null;
        }).get(5, TimeUnit.SECONDS);
        Map<String, Object> end = h.run("GO_POINT", "go3", Map.of("x", 8.0, "y", 6.0, "timeout", 15))
                .get(40, TimeUnit.SECONDS);
        assertThat(end).containsEntry("status", "ok").containsEntry("result", "timeout");
        assertThat(h.messages("stop_robot")).isNotEmpty();
    }

    @Test
    void obstacleAppearingOnThePathStopsTheRobotShortOfItAndEndsNotReached() throws Exception {
        h = RobotHarness.start(new Pose(4, 6, 0));
        h.system.simulation().call(s -> s.world().addObstacle(new Vec2(6.5, 6.0), 0.3)).get(5, TimeUnit.SECONDS);
        Map<String, Object> end = h.run("GO_POINT", "go4", Map.of("x", 9.0, "y", 6.0, "timeout", 60)).get(40, TimeUnit.SECONDS);
        assertThat(end).containsEntry("status", "ok").containsEntry("result", "not_reached");
        assertThat(h.await("autonomous_stopped", d -> true, 1).data().get("reason").toString()).startsWith("blocked");
        assertThat(h.system.simulation().call(s -> s.robot(RobotHarness.ROBOT).body().collisions()).get()).isZero();
        assertThat(h.truePose().x()).isBetween(5.5, 6.0);
    }
}
