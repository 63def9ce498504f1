package org.robograph.agent.nav;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The planner and the path follower, without any bus: a unicycle driven in closed loop on the map. */
class NavigationTest {
    private static final double RADIUS = 0.25;

    /** Two rooms (0..5 and 5..10 in x, 4 m deep) joined by a 0.7 m door centred at (5, 2). */
    static RobotMap twoRooms() {
        return new RobotMap(10, 4, List.of(
                new RobotMap.Wall(0, 0, 10, 0), new RobotMap.Wall(10, 0, 10, 4),
                new RobotMap.Wall(10, 4, 0, 4), new RobotMap.Wall(0, 4, 0, 0),
                new RobotMap.Wall(5, 0, 5, 1.65), new RobotMap.Wall(5, 2.35, 5, 4)));
    }

    private static AStarPlanner planner(RobotMap map) {
        return new AStarPlanner(OccupancyGrid.of(map, 0.05, RADIUS + 0.03));
    }

    @Test
    void planGoesThroughTheDoor() {
        Plan plan = planner(twoRooms()).plan(new Point(2, 3), new Point(8, 1));
        assertThat(plan.found()).isTrue();
        assertThat(plan.exact()).isTrue();
        assertThat(plan.path()).last().isEqualTo(new Point(8, 1));
        assertThat(plan.path()).anySatisfy(p -> {
            assertThat(p.x()).isBetween(4.9, 5.1);
            assertThat(p.y()).isBetween(1.9, 2.1);
        });
    }

    @Test
    void everyWaypointKeepsTheRobotOffTheWalls() {
        RobotMap map = twoRooms();
        Plan plan = planner(map).plan(new Point(2, 3), new Point(8, 1));
        assertThat(plan.path()).allSatisfy(p -> assertThat(map.clearance(p.x(), p.y())).isGreaterThan(RADIUS));
    }

    @Test
    void goalInsideAWallIsSnappedToTheNearestFreePoint() {
        Plan plan = planner(twoRooms()).plan(new Point(2, 3), new Point(5, 3));
        assertThat(plan.found()).isTrue();
        assertThat(plan.exact()).isFalse();
        assertThat(plan.reason()).get().asString().contains("inside an obstacle");
        assertThat(plan.path().get(plan.path().size() - 1).distanceTo(new Point(5, 3))).isBetween(0.25, 0.5);
    }

    @Test
    void unreachableGoalHasNoPlan() {
        RobotMap closed = new RobotMap(10, 4, List.of(new RobotMap.Wall(0, 0, 10, 0), new RobotMap.Wall(10, 0, 10, 4),
                new RobotMap.Wall(10, 4, 0, 4), new RobotMap.Wall(0, 4, 0, 0), new RobotMap.Wall(5, 0, 5, 4)));
        Plan plan = planner(closed).plan(new Point(2, 2), new Point(8, 2));
        assertThat(plan.found()).isFalse();
        assertThat(plan.reason()).get().asString().contains("unreachable");
    }

    @Test
    void doorNarrowerThanTheRobotIsImpassable() {
        RobotMap narrow = new RobotMap(10, 4, List.of(new RobotMap.Wall(0, 0, 10, 0), new RobotMap.Wall(10, 0, 10, 4),
                new RobotMap.Wall(10, 4, 0, 4), new RobotMap.Wall(0, 4, 0, 0),
                new RobotMap.Wall(5, 0, 5, 1.75), new RobotMap.Wall(5, 2.25, 5, 4)));
        assertThat(planner(narrow).plan(new Point(2, 2), new Point(8, 2)).found()).isFalse();
    }

    /** Drives a perfect unicycle with the follower's commands; returns the closest approach to any wall. */
    private static double[] drive(RobotMap map, Plan plan, double x, double y, double th, PathFollower.Sonar sonar,
                                  double seconds, PathFollower.Status[] end) {
        PathFollower f = new PathFollower(plan.path(), RADIUS, PathFollower.Tuning.DEFAULT);
        double dt = 0.05;
        double minClear = Double.POSITIVE_INFINITY;
        for (double t = 0; t < seconds; t += dt) {
            PathFollower.Output out = f.update(x, y, th, sonar, t);
            end[0] = out.status();
            if (out.status() != PathFollower.Status.FOLLOWING) {
                break;
            }
            x += out.command().v() * Math.cos(th) * dt;
            y += out.command().v() * Math.sin(th) * dt;
            th += out.command().w() * dt;
            minClear = Math.min(minClear, map.clearance(x, y));
        }
        return new double[] {x, y, minClear};
    }

    @Test
    void followerReachesTheGoalThroughTheDoorWithoutTouching() {
        RobotMap map = twoRooms();
        Plan plan = planner(map).plan(new Point(2, 3), new Point(8, 1));
        PathFollower.Status[] end = new PathFollower.Status[1];
        double[] r = drive(map, plan, 2, 3, Math.PI, PathFollower.Sonar.NONE, 60, end);
        assertThat(end[0]).isEqualTo(PathFollower.Status.REACHED);
        assertThat(Math.hypot(r[0] - 8, r[1] - 1)).isLessThan(0.1);
        assertThat(r[2]).isGreaterThan(RADIUS);
    }

    @Test
    void obstacleAheadStopsTheRobotAndEventuallyBlocks() {
        RobotMap map = RobotMap.box(10, 4);
        Plan plan = planner(map).plan(new Point(1, 2), new Point(9, 2));
        double[] ranges = new double[16];
        double[] angles = new double[16];
        for (int i = 0; i < 16; i++) {
            angles[i] = 2 * Math.PI * i / 16;
            ranges[i] = Double.NaN;
        }
        ranges[0] = 0.05; // something right in front
        PathFollower f = new PathFollower(plan.path(), RADIUS, PathFollower.Tuning.DEFAULT);
        var sonar = new PathFollower.Sonar(ranges, angles, 0.25);
        PathFollower.Output first = f.update(1, 2, 0, sonar, 0);
        assertThat(first.command().v()).isZero();
        assertThat(f.update(1, 2, 0, sonar, 6).status()).isEqualTo(PathFollower.Status.BLOCKED);
    }

    @Test
    void doorJambsBesideTheCorridorDoNotSlowTheRobot() {
        double[] ranges = new double[16];
        double[] angles = new double[16];
        for (int i = 0; i < 16; i++) {
            angles[i] = 2 * Math.PI * i / 16;
            ranges[i] = Double.NaN;
        }
        // centred in a 0.7 m door: the jambs 0.35 m to either side, seen at 67.5 and 90 degrees
        ranges[3] = 0.129;
        ranges[13] = 0.129;
        ranges[4] = 0.1;
        ranges[12] = 0.1;
        PathFollower f = new PathFollower(List.of(new Point(5, 2)), RADIUS, PathFollower.Tuning.DEFAULT);
        assertThat(f.frontClearance(new PathFollower.Sonar(ranges, angles, 0.25))).isInfinite();
    }
}
