package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.robograph.nets.model.PetriNet;

/** A long analysis stops on request with an incomplete result that says "cancelled". */
class CancellationTest {
    /** 16·2^16 = 1,048,576 markings: far more than one cancel-check interval. */
    private static final PetriNet BIG = ScalableNets.tokenRing(16);

    @Test
    void aCancelRequestStopsTheExplorationAtTheNextCheck() {
        AtomicInteger asked = new AtomicInteger();
        AnalysisReport r = Analyzer.analyzeBinary(BIG,
                Analyzer.Options.defaults().withCancel(() -> asked.incrementAndGet() >= 3));
        assertThat(r.complete()).isFalse();
        assertThat(r.cancelled()).isTrue();
        assertThat(r.stopReason()).isEqualTo("cancelled");
        assertThat(asked.get()).isEqualTo(3);
        // stopped within one interval after the third look: states found so far, far fewer than all
        assertThat(r.states()).isGreaterThanOrEqualTo(3L * StateSpace.CANCEL_CHECK_INTERVAL).isLessThan(1L << 20);
        assertThat(r.live()).isEmpty();
        assertThat(r.deadTransitions()).isEmpty();
    }

    @Test
    void aCancelledPtAnalysisIsIncompleteToo() {
        AnalysisReport r = Analyzer.analyzePt(BIG, Analyzer.Options.defaults().withCancel(() -> true));
        assertThat(r.cancelled()).isTrue();
        assertThat(r.states()).isLessThan(1L << 20);
    }

    @Test
    void anInterruptedThreadCancelsAndKeepsItsInterruptFlag() {
        Thread.currentThread().interrupt();
        AnalysisReport r;
        try {
            r = Analyzer.analyzeBinary(BIG, Analyzer.Options.defaults());
        } finally {
            assertThat(Thread.interrupted()).as("interrupt flag left set").isTrue();
        }
        assertThat(r.cancelled()).isTrue();
        assertThat(r.states()).isLessThan(1L << 20);
    }

    @Test
    void anotherThreadCanCancelARunningAnalysis() throws Exception {
        AtomicBoolean cancel = new AtomicBoolean();
        CountDownLatch running = new CountDownLatch(1);
        CountDownLatch decided = new CountDownLatch(1);
        CompletableFuture<AnalysisReport> analysis = CompletableFuture.supplyAsync(() ->
                Analyzer.analyzeBinary(BIG, Analyzer.Options.defaults().withCancel(() -> {
                    running.countDown();
                    try {
                        // the first look waits for the other thread's decision, so the test does not race it
                        decided.await(30, TimeUnit.SECONDS);
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                    }
                    return cancel.get();
                })));
        assertThat(running.await(30, TimeUnit.SECONDS)).isTrue();
        cancel.set(true);
        decided.countDown();
        AnalysisReport r = analysis.get(30, TimeUnit.SECONDS);
        assertThat(r.cancelled()).isTrue();
        assertThat(r.states()).isLessThan(1L << 20);
    }

    @Test
    void anUncancelledAnalysisIsNotMarkedCancelled() {
        AnalysisReport r = Analyzer.analyzeBinary(ScalableNets.tokenRing(10),
                Analyzer.Options.defaults().withCancel(() -> false));
        assertThat(r.complete()).isTrue();
        assertThat(r.cancelled()).isFalse();
        assertThat(r.states()).isEqualTo(10L << 10);
    }

    @Test
    void hittingMaxStatesIsNotACancellation() {
        AnalysisReport r = Analyzer.analyzeBinary(BIG, Analyzer.Options.defaults().withLimits(new Limits(100, 1L << 30)));
        assertThat(r.complete()).isFalse();
        assertThat(r.cancelled()).isFalse();
    }
}
