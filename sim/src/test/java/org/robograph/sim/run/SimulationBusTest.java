package org.robograph.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Optional;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.SimClock;

/** A paced simulation with clients does not run ahead of the bus it reads its own sim_clock back from. */
@Tag("socket")
class SimulationBusTest {

    private static void await(BooleanSupplier condition, long millis) throws InterruptedException {
        long deadline = System.nanoTime() + millis * 1_000_000;
        while (!condition.getAsBoolean()) {
            assertThat(System.nanoTime()).as("condition not met within %d ms", millis).isLessThan(deadline);
            java.util.concurrent.locks.LockSupport.parkNanos(1_000_000);
        }
    }

    @Test
    void loopWaitsWhileTheBusIsGoneAndRunsOnAtPaceWhileItIsThere() throws Exception {
        BrokerServer broker = BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build());
        try (Simulation sim = new Simulation(SimulatorSupportProvider.world("office"),
                SimClock.paced(Simulation.epoch(), 20, SimClock.Wall.SYSTEM))) {
            sim.addRobot("r1", new Pose(4, 6, 0));
            sim.connect("127.0.0.1", broker.port(), Optional.empty());
            sim.start();
            await(() -> sim.time() > 3, 20_000);
            broker.close();
            double stopped = sim.time();
            // no sim_clock comes back: the loop holds at most MAX_AHEAD_OF_BUS past the last one it read
            await(() -> sim.busWait().toMillis() > 1500, 20_000);
            assertThat(sim.time() - stopped).isLessThan(Simulation.MAX_AHEAD_OF_BUS + 2 * Simulation.PROBE_PERIOD + 0.1);
            assertThat(sim.clock().slipped()).isGreaterThanOrEqualTo(sim.busWait().minusMillis(100));
        } finally {
            broker.close();
        }
    }
}
