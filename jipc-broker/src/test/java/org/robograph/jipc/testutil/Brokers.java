package org.robograph.jipc.testutil;

import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;

import java.time.Duration;
import java.util.function.BooleanSupplier;

/** Test fixtures: brokers on ephemeral loopback ports, and waiting with a deadline. */
public final class Brokers {
    private Brokers() {
    }

    /** A builder with test defaults: port 0, loopback, two I/O threads. */
    public static BrokerConfig.Builder config() {
        return BrokerConfig.builder().port(0).bind("127.0.0.1").ioThreads(2);
    }

    public static BrokerServer start() throws Exception {
        return BrokerServer.start(config().build());
    }

    /** Polls {@code condition} until true or the deadline; fails with {@code what} otherwise. */
    public static void await(String what, Duration deadline, BooleanSupplier condition) throws InterruptedException {
        long end = System.nanoTime() + deadline.toNanos();
        while (!condition.getAsBoolean()) {
            if (System.nanoTime() > end) {
                throw new AssertionError("timed out waiting for: " + what);
            }
            Thread.sleep(5);
        }
    }
}
