package org.robograph.bench.dispatch;

import java.time.Clock;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OperationsPerInvocation;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.DispatcherThread;
import org.robograph.dispatch.SerialExecutor;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.dispatch.bus.InMemoryBus;
import org.robograph.dispatch.engine.VirtualClock;

/**
 * The three measurements of issue 4: (a) firings per second on a 1,000-transition cyclic net, (b) time
 * from an event entering the dispatcher to the action it causes being published, (c) one broadcast
 * reaching 10,000 instances that each fire a transition and publish.
 */
public class DispatchBenchmarks {
    static final int RING = 1_000;
    static final int INSTANCES = 10_000;

    /** (a) One {@code tick} fires the whole ring: 1,000 firings per operation. */
    @State(Scope.Thread)
    public static class Ring {
        @Param({"false"})
        public boolean status;
        Dispatcher dispatcher;
        BusMessage tick;

        @Setup(Level.Trial)
        public void setUp() {
            InMemoryBus bus = new InMemoryBus();
            dispatcher = BenchNets.dispatcher(bus, new SerialExecutor(), new VirtualClock(), status, BenchNets.ring(RING));
            BenchNets.start(dispatcher, "RING", "ring");
            tick = BusMessage.of("tick", "r1/mod", Map.of());
        }
    }

    @Benchmark
    @BenchmarkMode(Mode.Throughput)
    @OutputTimeUnit(TimeUnit.SECONDS)
    @OperationsPerInvocation(RING)
    public long firingThroughput(Ring s) {
        s.dispatcher.receive(s.tick);
        return s.dispatcher.seq();
    }

    /** (b) in the loop: {@code ping} in, {@code pong} published, on the dispatcher thread. */
    @State(Scope.Thread)
    public static class PingInLoop {
        Dispatcher dispatcher;
        BusMessage ping;
        final AtomicLong pongs = new AtomicLong();

        @Setup(Level.Trial)
        public void setUp() {
            InMemoryBus bus = new InMemoryBus();
            dispatcher = BenchNets.dispatcher(bus, new SerialExecutor(), new VirtualClock(), true, BenchNets.pingPong());
            BenchNets.module(bus).subscribe("pong", "*", m -> pongs.incrementAndGet());
            BenchNets.start(dispatcher, "PING", "ping");
            ping = BusMessage.of("ping", "r1/mod", Map.of());
        }
    }

    @Benchmark
    @BenchmarkMode(Mode.SampleTime)
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public long eventToPublishInLoop(PingInLoop s) {
        long before = s.pongs.get();
        s.dispatcher.receive(s.ping);
        if (s.pongs.get() != before + 1) {
            throw new IllegalStateException("no pong");
        }
        return before;
    }

    /** (b) across threads: the event is handed to the dispatcher thread, the caller waits for the pong. */
    @State(Scope.Thread)
    public static class PingThreaded {
        Dispatcher dispatcher;
        DispatcherThread loop;
        BusMessage ping;
        final AtomicLong pongs = new AtomicLong();

        @Setup(Level.Trial)
        public void setUp() {
            InMemoryBus bus = new InMemoryBus();
            loop = new DispatcherThread("bench");
            dispatcher = BenchNets.dispatcher(bus, loop, Clock.systemUTC(), true, BenchNets.pingPong());
            BenchNets.module(bus).subscribe("pong", "*", m -> pongs.incrementAndGet());
            BenchNets.start(dispatcher, "PING", "ping");
            ping = BusMessage.of("ping", "r1/mod", Map.of());
        }

        @TearDown(Level.Trial)
        public void tearDown() {
            loop.close();
        }
    }

    @Benchmark
    @BenchmarkMode(Mode.SampleTime)
    @OutputTimeUnit(TimeUnit.MICROSECONDS)
    public long eventToPublishAcrossThreads(PingThreaded s) {
        long target = s.pongs.get() + 1;
        s.dispatcher.receive(s.ping);
        long spins = 0;
        while (s.pongs.get() < target) {
            if (++spins > 1_000_000_000L) {
                throw new IllegalStateException("no pong");
            }
            Thread.onSpinWait();
        }
        return spins;
    }

    /** (c) 10,000 instances wait for {@code go}; each broadcast fires all of them. */
    @State(Scope.Thread)
    public static class Broadcast {
        @Param({"false", "true"})
        public boolean status;
        Dispatcher dispatcher;
        BusMessage go;
        final AtomicLong acks = new AtomicLong();

        @Setup(Level.Trial)
        public void setUp() {
            InMemoryBus bus = new InMemoryBus();
            dispatcher = BenchNets.dispatcher(bus, new SerialExecutor(), new VirtualClock(), status, BenchNets.waiter());
            BenchNets.module(bus).subscribe("ack", "*", m -> acks.incrementAndGet());
            for (int i = 0; i < INSTANCES; i++) {
                BenchNets.start(dispatcher, "WAITER", "w" + i);
            }
            go = BusMessage.of("go", "r1/mod", Map.of());
        }
    }

    @Benchmark
    @BenchmarkMode(Mode.SampleTime)
    @OutputTimeUnit(TimeUnit.MILLISECONDS)
    public long broadcastTo10k(Broadcast s) {
        long before = s.acks.get();
        s.dispatcher.receive(s.go);
        if (s.acks.get() != before + INSTANCES) {
            throw new IllegalStateException("only " + (s.acks.get() - before) + " instances reacted");
        }
        return before;
    }
}
