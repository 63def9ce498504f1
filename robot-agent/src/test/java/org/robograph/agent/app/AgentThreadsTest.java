package org.robograph.agent.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class AgentThreadsTest {
    private final AgentThreads threads = AgentThreads.of(3, "test-worker");

    @Test
    void laneRunsItsTasksOneAtATimeInSubmissionOrder() throws Exception {
        AgentThreads.Lane lane = threads.lane("m");
        List<Integer> seen = new ArrayList<>(); // no lock: the lane is the only writer
        AtomicInteger running = new AtomicInteger();
        AtomicInteger overlaps = new AtomicInteger();
        CountDownLatch done = new CountDownLatch(1);
        int n = 10_000;
        for (int i = 0; i < n; i++) {
            int k = i;
            lane.execute(() -> {
                if (running.incrementAndGet() > 1) {
                    overlaps.incrementAndGet();
                }
                seen.add(k);
                running.decrementAndGet();
                if (k == n - 1) {
                    done.countDown();
                }
            });
        }
        assertThat(done.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(overlaps).hasValue(0);
        assertThat(seen).hasSize(n).isSorted();
    }

    @Test
    void lanesShareTheWorkers() throws Exception {
        Set<String> names = ConcurrentHashMap.newKeySet();
        CountDownLatch done = new CountDownLatch(50);
        for (int i = 0; i < 50; i++) {
            threads.lane("m" + i).execute(() -> {
                names.add(Thread.currentThread().getName());
                done.countDown();
            });
        }
        assertThat(done.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(names).isNotEmpty().allMatch(n -> n.startsWith("test-worker-")).hasSizeLessThanOrEqualTo(3);
    }

    @Test
    void closedLaneDropsTasks() throws Exception {
        AgentThreads.Lane lane = threads.lane("m");
        lane.close();
        AtomicInteger ran = new AtomicInteger();
        lane.execute(ran::incrementAndGet);
        CountDownLatch other = new CountDownLatch(1);
        AgentThreads.Lane next = threads.lane("n");
        next.execute(other::countDown);
        assertThat(other.await(10, TimeUnit.SECONDS)).isTrue();
        assertThat(ran).hasValue(0);
    }

    @Test
    void inLaneIsTrueOnlyInsideTheLanesTask() throws Exception {
        AgentThreads.Lane lane = threads.lane("m");
        java.util.concurrent.CompletableFuture<Boolean> inside = new java.util.concurrent.CompletableFuture<>();
        lane.execute(() -> inside.complete(lane.inLane()));
        assertThat(inside.get(10, TimeUnit.SECONDS)).isTrue();
        assertThat(lane.inLane()).isFalse();
    }
}
