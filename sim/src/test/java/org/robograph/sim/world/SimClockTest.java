package org.robograph.sim.world;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class SimClockTest {
    private static final Instant EPOCH = Instant.parse("2024-01-01T00:00:00Z");

    /** Wall time that moves only when the clock sleeps. */
    static final class FakeWall implements SimClock.Wall {
        long now;
        final List<Long> sleeps = new ArrayList<>();

        @Override
        public long nanoTime() {
            return now;
        }

        @Override
        public void sleepNanos(long nanos) {
            sleeps.add(nanos);
            now += nanos;
        }
    }

    @Test
    void virtualClockAdvancesWithoutWaiting() throws Exception {
        SimClock c = SimClock.virtual(EPOCH);
        c.advance(Duration.ofHours(1));
        assertThat(c.now()).isEqualTo(EPOCH.plus(Duration.ofHours(1)));
        assertThat(c.isVirtual()).isTrue();
    }

    @Test
    void tenTimesFasterWaitsATenthOfTheSimulatedTime() throws Exception {
        FakeWall wall = new FakeWall();
        SimClock c = SimClock.paced(EPOCH, 10, wall);
        c.advance(Duration.ofSeconds(1));
        assertThat(wall.sleeps).containsExactly(100_000_000L);
    }

    @Test
    void pacedClockDoesNotWaitWhenTheStepTookLongerThanItsShare() throws Exception {
        FakeWall wall = new FakeWall();
        SimClock c = SimClock.paced(EPOCH, 1, wall);
        wall.now = 1_200_000_000L;
        long late = c.advance(Duration.ofSeconds(1));
        assertThat(wall.sleeps).isEmpty();
        assertThat(late).isEqualTo(200_000_000L);
        assertThat(c.lag()).isEqualTo(Duration.ofMillis(200));
        assertThat(c.slipped()).isZero();
    }

    @Test
    void stepOnTimeIsNotLate() throws Exception {
        FakeWall wall = new FakeWall();
        SimClock c = SimClock.paced(EPOCH, 20, wall);
        assertThat(c.advance(Duration.ofMillis(10))).isZero();
        assertThat(wall.sleeps).containsExactly(500_000L);
    }

    @Test
    void clockFarBehindSlipsItsScheduleInsteadOfBurstingThroughTheBacklog() throws Exception {
        FakeWall wall = new FakeWall();
        SimClock c = SimClock.paced(EPOCH, 20, wall);
        wall.now = 1_000_000_000L; // a wall second lost: 20 simulated seconds at 20x
        long late = c.advance(Duration.ofMillis(10));
        assertThat(late).isEqualTo(1_000_000_000L - 500_000L);
        // at most 250 ms of simulated time (12.5 ms of wall time at 20x) is caught up without waiting
        assertThat(c.lag()).isEqualTo(Duration.ofNanos(12_500_000L));
        assertThat(c.slipped()).isEqualTo(Duration.ofNanos(1_000_000_000L - 500_000L - 12_500_000L));
        int withoutWaiting = 0;
        while (true) {
            c.advance(Duration.ofMillis(10));
            if (!wall.sleeps.isEmpty()) {
                break;
            }
            withoutWaiting++;
        }
        assertThat(withoutWaiting).isEqualTo(25);
    }

    @Test
    void unboundedClockCatchesUpEverything() throws Exception {
        FakeWall wall = new FakeWall();
        SimClock c = SimClock.paced(EPOCH, 1, wall, Duration.ofDays(1));
        wall.now = 2_000_000_000L;
        c.advance(Duration.ofSeconds(1));
        assertThat(c.lag()).isEqualTo(Duration.ofSeconds(1));
        assertThat(c.slipped()).isZero();
    }

    @Test
    void javaClockViewReadsSimulatedTime() throws Exception {
        SimClock c = SimClock.virtual(EPOCH);
        var clock = c.asClock();
        c.advance(Duration.ofMillis(250));
        assertThat(clock.instant()).isEqualTo(EPOCH.plusMillis(250));
    }
}
