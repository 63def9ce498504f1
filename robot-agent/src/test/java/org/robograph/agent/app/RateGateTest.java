package org.robograph.agent.app;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class RateGateTest {

    /** Offers {@code value(i)} at i * step for {@code seconds}; returns the times that went out. */
    private static List<Double> run(RateGate<Integer> gate, double step, double seconds, java.util.function.IntUnaryOperator value) {
        List<Double> out = new ArrayList<>();
        for (int i = 0; i * step < seconds - 1e-9; i++) {
            double t = i * step;
            if (gate.offer(value.applyAsInt(i), t)) {
                out.add(t);
            }
        }
        return out;
    }

    @Test
    void changingReadingsAt50HzGoOutAt20HzOnAverage() {
        List<Double> out = run(new RateGate<>(0.05, 0.25), 0.02, 10, i -> i);
        assertThat(out).hasSize(200);
    }

    @Test
    void unchangedReadingGoesOutOncePerKeepAlive() {
        List<Double> out = run(new RateGate<>(0.05, 0.25), 0.02, 2.01, i -> 7);
        // the first reading, then the first sample at least 0.25 s after the last one sent: 0, 0.26, 0.52, ...
        assertThat(out).hasSize(8);
        for (int i = 1; i < out.size(); i++) {
            assertThat(out.get(i) - out.get(i - 1)).isCloseTo(0.26, org.assertj.core.data.Offset.offset(1e-9));
        }
    }

    @Test
    void readingHeldBackAsTooEarlyGoesOutWhenDueIfStillDifferent() {
        RateGate<Integer> gate = new RateGate<>(0.05, 1.0);
        assertThat(gate.offer(1, 0.0)).isTrue();
        assertThat(gate.offer(2, 0.02)).isFalse();
        // the robot stopped at 2: the next reading is the same as the held-back one, but not as the one sent
        assertThat(gate.offer(2, 0.06)).isTrue();
        assertThat(gate.offer(2, 0.12)).isFalse();
    }

    @Test
    void everyChangeGoesOutWithoutPeriod() {
        List<Double> out = run(new RateGate<>(0, 1.0), 0.1, 1.0, i -> i / 2);
        assertThat(out).containsExactly(0.0, 0.2, 0.4, 0.6000000000000001, 0.8);
    }

    @Test
    void keepAliveMustBePositive() {
        assertThatThrownBy(() -> new RateGate<>(0.1, 0)).isInstanceOf(IllegalArgumentException.class);
    }
}
