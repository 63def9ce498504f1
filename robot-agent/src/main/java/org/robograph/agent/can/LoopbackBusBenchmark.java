package org.robograph.agent.can;

import java.time.Duration;
import java.util.concurrent.atomic.AtomicLong;

/**
 * Prints how many frames per second an unlimited {@link LoopbackCanBus} network delivers from one
 * sender to three listening nodes (8-byte frames). Argument: seconds to measure (default 2).
 */
public final class LoopbackBusBenchmark {
    private LoopbackBusBenchmark() {
    }

    public static void main(String[] args) throws CanBusException {
        double seconds = args.length > 0 ? Double.parseDouble(args[0]) : 2;
        run(0.5);
        double rate = run(seconds);
        System.out.printf("loopback CAN: %.0f frames/s sent, each delivered to 3 nodes (8-byte frames, listeners)%n", rate);
        System.out.printf("  (a real 1 Mbit/s bus carries at most %d such frames/s)%n",
                1_000_000 / LoopbackCanBus.frameBits(CanFrame.standard(1, new byte[8])));
    }

    /** Frames per second sent over about {@code seconds}. */
    public static double run(double seconds) throws CanBusException {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus sender = net.openNode("sender");
            AtomicLong received = new AtomicLong();
            for (int i = 0; i < 3; i++) {
                net.openNode("rx" + i).onReceive(f -> received.incrementAndGet());
            }
            CanFrame frame = CanFrame.standard(0x181, new byte[8]);
            long start = System.nanoTime();
            long end = start + Duration.ofMillis((long) (seconds * 1000)).toNanos();
            long sent = 0;
            long now;
            do {
                for (int i = 0; i < 1000; i++) {
                    sender.send(frame);
                }
                sent += 1000;
                now = System.nanoTime();
            } while (now < end);
            if (received.get() != 3 * sent) {
                throw new IllegalStateException("lost frames: sent " + sent + ", received " + received.get() + " of " + 3 * sent);
            }
            return sent / ((now - start) / 1e9);
        }
    }
}
