package org.robograph.agent.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class SteppedTimeTest {
    private Instant now = Instant.parse("2026-01-01T00:00:00Z");
    private final Clock clock = new Clock() {
        @Override
        public ZoneOffset getZone() {
            return ZoneOffset.UTC;
        }

        @Override
        public Clock withZone(java.time.ZoneId zone) {
            return this;
        }

        @Override
        public Instant instant() {
            return now;
        }
    };

    @Test
    void tasksRunWhenTheirTimeHasComeInOrder() {
        SteppedTime t = new SteppedTime(clock);
        List<String> ran = new ArrayList<>();
        t.schedule(Duration.ofMillis(200), () -> ran.add("b"));
        t.schedule(Duration.ofMillis(100), () -> ran.add("a"));
        var c = t.schedule(Duration.ofMillis(150), () -> ran.add("cancelled"));
        c.cancel();
        now = now.plusMillis(150);
        t.runDue();
        assertThat(ran).containsExactly("a");
        now = now.plusMillis(100);
        t.runDue();
        assertThat(ran).containsExactly("a", "b");
    }

    @Test
    void everyRepeatsUntilCancelled() {
        SteppedTime t = new SteppedTime(clock);
        List<Instant> ran = new ArrayList<>();
        var c = t.every(Duration.ofMillis(100), () -> ran.add(now));
        for (int i = 0; i < 10; i++) {
            now = now.plusMillis(50);
            t.runDue();
        }
        assertThat(ran).hasSize(5);
        c.cancel();
        now = now.plusSeconds(1);
        t.runDue();
        assertThat(ran).hasSize(5);
    }
}
