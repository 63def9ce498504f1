package org.robograph.sim.demo;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Duration;
import java.time.Instant;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/** The demo processes' common time: still until started, then speed x the wall clock since the shared start. */
class SharedTimeTest {
    private static final Instant EPOCH = Instant.parse("2030-01-01T00:00:00Z");
    private final SharedTime time = new SharedTime(100, EPOCH);

    @AfterEach
    void close() {
        time.close();
    }

    @Test
    void standsStillAtTheEpochUntilStarted() {
        assertThat(time.clock().instant()).isEqualTo(EPOCH);
        assertThat(time.elapsed()).isZero();
        assertThat(time.wall().nanoTime()).isZero();
    }

    @Test
    void countsFromTheSharedStartInstantAtItsSpeed() {
        time.start(System.currentTimeMillis() - 1000);
        // one wall second ago at 100x: at least 100 simulated seconds, on the clock too
        assertThat(time.elapsed()).isBetween(100.0, 200.0);
        assertThat(time.clock().instant()).isAfterOrEqualTo(EPOCH.plusSeconds(100));
    }

    @Test
    void aTimerSetBeforeTheStartFiresAtItsSimulatedTimeAfterIt() throws Exception {
        CountDownLatch fired = new CountDownLatch(1);
        AtomicReference<Double> at = new AtomicReference<>();
        time.schedule(Duration.ofSeconds(50), () -> {
            at.set(time.elapsed());
            fired.countDown();
        });
        assertThat(fired.getCount()).isOne();
        time.start(System.currentTimeMillis());
        assertThat(fired.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(at.get()).isGreaterThanOrEqualTo(50.0);
    }

    @Test
    void aCancelledTimerDoesNotFire() throws Exception {
        time.start(System.currentTimeMillis());
        CountDownLatch fired = new CountDownLatch(1);
        CountDownLatch later = new CountDownLatch(1);
        time.schedule(Duration.ofSeconds(10), fired::countDown).cancel();
        time.schedule(Duration.ofSeconds(20), later::countDown);
        assertThat(later.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(fired.getCount()).isOne();
    }
}
