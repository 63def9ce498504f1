package org.robograph.sim.sensors;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.SimWorld;
import org.robograph.sim.world.WorldReader;

class SensorsTest {

    private static SimWorld room() throws Exception {
        return new SimWorld(new WorldReader().readString("""
                name: room
                size: [10, 10]
                walls:
                  - rect: [[0, 0], [10, 10]]
                  - segment: [[5, 6], [5, 9]]
                people:
                  - name: alice
                    path: [{t: 0, at: [3, 5]}]
                  - name: hidden
                    path: [{t: 0, at: [7, 7.5]}]
                """, "room.yaml"));
    }

    @Test
    void forwardSonarReadsTheDistanceToAKnownWallWithinNoise() throws Exception {
        SimWorld w = room();
        SonarRing sonar = new SonarRing(8, 0.25, Math.toRadians(15), 5, 5, 0.01, 7);
        Pose p = new Pose(8, 2, 0);
        double[] stats = new double[200];
        for (int i = 0; i < stats.length; i++) {
            stats[i] = sonar.read(w, p)[0];
        }
        double mean = Arrays.stream(stats).average().orElseThrow();
        // wall at x = 10, sensor face at 8.25; the cone edge (7.5 deg) is slightly longer than the axis
        assertThat(mean).isCloseTo(1.75, within(0.005));
        assertThat(Arrays.stream(stats).boxed().toList()).allSatisfy(r -> assertThat(r).isCloseTo(1.75, within(0.05)));
    }

    @Test
    void sonarConeSeesAnObstacleOffItsAxis() throws Exception {
        SimWorld w = room();
        SonarRing narrowRay = new SonarRing(1, 0, Math.toRadians(0), 1, 5, 0, 1);
        SonarRing cone = new SonarRing(1, 0, Math.toRadians(30), 7, 5, 0, 1);
        w.addObstacle(new org.robograph.sim.world.Vec2(8, 2.5), 0.1);
        Pose p = new Pose(6, 2, 0);
        assertThat(narrowRay.read(w, p)[0]).isCloseTo(4, within(1e-9));
        assertThat(cone.read(w, p)[0]).isLessThan(2.1);
    }

    @Test
    void sonarWithoutEchoInRangeReadsInfinityAndNoEchoInMillimetres() throws Exception {
        SimWorld w = room();
        SonarRing sonar = new SonarRing(1, 0, 0, 1, 1.0, 0, 1);
        Pose p = new Pose(5, 2, Math.PI / 2);
        assertThat(sonar.read(w, p)[0]).isInfinite();
        assertThat(sonar.readMillimetres(w, p)[0]).isEqualTo(0xFFFF);
    }

    @Test
    void sameSeedGivesTheSameNoise() throws Exception {
        SimWorld w = room();
        Pose p = new Pose(8, 2, 0);
        assertThat(SonarRing.standard(3).read(w, p)).containsExactly(SonarRing.standard(3).read(w, p));
    }

    @Test
    void laserScanSeesWallsAroundTheRobot() throws Exception {
        SimWorld w = room();
        LaserScanner laser = new LaserScanner(181, Math.PI, 7, 0, 1);
        double[] scan = laser.scan(w, new Pose(8, 2, 0));
        assertThat(scan[90]).isCloseTo(2, within(1e-9));
        assertThat(scan[0]).isCloseTo(2, within(1e-9));
        assertThat(scan[180]).isInfinite();
    }

    @Test
    void personInTheFieldOfViewIsDetectedWithBearingAndDistance() throws Exception {
        SimWorld w = room();
        var seen = PersonDetector.standard().detect(w, new Pose(1, 5, 0));
        assertThat(seen).extracting(PersonDetector.Detection::name).containsExactly("alice");
        assertThat(seen.get(0).distance()).isCloseTo(2, within(1e-9));
        assertThat(seen.get(0).bearing()).isCloseTo(0, within(1e-9));
    }

    @Test
    void personBehindAWallIsNotDetected() throws Exception {
        SimWorld w = room();
        var seen = new PersonDetector(Math.toRadians(60), 8).detect(w, new Pose(2, 7.5, 0));
        assertThat(seen).extracting(PersonDetector.Detection::name).doesNotContain("hidden");
    }

    @Test
    void personOutsideTheFieldOfViewIsNotDetected() throws Exception {
        SimWorld w = room();
        assertThat(PersonDetector.standard().detect(w, new Pose(1, 5, Math.PI))).isEmpty();
    }

    @Test
    void personBeyondRangeIsNotDetected() throws Exception {
        SimWorld w = room();
        assertThat(new PersonDetector(Math.toRadians(60), 1.5).detect(w, new Pose(1, 5, 0))).isEmpty();
    }
}
