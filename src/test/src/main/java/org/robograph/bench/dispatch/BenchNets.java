package org.robograph.bench.dispatch;

import java.time.Clock;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Executor;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.NetSource;
import org.robograph.dispatch.bus.Bus;
import org.robograph.dispatch.bus.InMemoryBus;
import org.robograph.dispatch.engine.VirtualClock;
import org.robograph.dispatch.engine.VirtualScheduler;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.PetriNetBuilder;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;

/** The nets and dispatchers the benchmarks run. */
final class BenchNets {
    static final String DISPATCHER = "r1/dispatch";

    private BenchNets() {
    }

    /** A ring of {@code n} places and transitions: {@code t0} waits for {@code tick}, the others are immediate. */
    static PetriNet ring(int n) {
        PetriNetBuilder b = PetriNet.builder("RING");
        for (int i = 0; i < n; i++) {
            if (i == 0) {
                b.markedPlace("p0");
            } else {
                b.place("p" + i);
            }
        }
        for (int i = 0; i < n; i++) {
            b.transition(new Transition("t" + i, "t" + i, Optional.empty(), 0,
                    i == 0 ? Optional.of(Trigger.OnMessage.of("tick")) : Optional.empty(), Optional.empty(), List.of()));
            b.arc("p" + i, "t" + i).arc("t" + i, "p" + ((i + 1) % n));
        }
        return b.build();
    }

    /** {@code ping} enters a place that publishes {@code pong}; an immediate transition returns. */
    static PetriNet pingPong() {
        return PetriNet.builder("PING")
                .markedPlace("idle").place("answer", Action.Publish.of("pong"))
                .transition("back")
                .transition(new Transition("ping", "ping", Optional.empty(), 0, Optional.of(Trigger.OnMessage.of("ping")),
                        Optional.empty(), List.of()))
                .chain("idle", "ping", "answer").chain("answer", "back", "idle")
                .build();
    }

    /** Waits for {@code go}, fires back into its place and publishes {@code ack}. */
    static PetriNet waiter() {
        return PetriNet.builder("WAITER")
                .markedPlace("wait")
                .transition(new Transition("go", "go", Optional.empty(), 0, Optional.of(Trigger.OnMessage.of("go")),
                        Optional.empty(), List.of(Action.Publish.of("ack"))))
                .arc("wait", "go").arc("go", "wait")
                .build();
    }

    static Dispatcher dispatcher(InMemoryBus bus, Executor loop, Clock clock, boolean status, PetriNet... nets) {
        VirtualClock vc = clock instanceof VirtualClock v ? v : new VirtualClock();
        return new Dispatcher(Dispatcher.Config.named(DISPATCHER).withPublishStatus(status), bus.client(DISPATCHER),
                clock, new VirtualScheduler(vc), loop, NetSource.of(nets));
    }

    static void start(Dispatcher d, String net, String id) {
        d.request("r1/mod", Map.of("net", net, "id", id));
    }

    static Bus module(InMemoryBus bus) {
        return bus.client("r1/mod");
    }
}
