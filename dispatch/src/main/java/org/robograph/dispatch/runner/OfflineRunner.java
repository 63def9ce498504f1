package org.robograph.dispatch.runner;

import java.io.Writer;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.DispatcherListener;
import org.robograph.dispatch.NetSource;
import org.robograph.dispatch.SerialExecutor;
import org.robograph.dispatch.StatusEvent;
import org.robograph.dispatch.bus.InMemoryBus;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.dispatch.engine.StatusKind;
import org.robograph.dispatch.engine.VirtualClock;
import org.robograph.dispatch.engine.VirtualScheduler;
import org.robograph.nets.model.PetriNet;

/**
 * Runs a net without a robot (NET-FORMAT.md, the offline runner): the net is a parallel task of
 * priority 0 owned by {@code local}, on an in-memory bus, in virtual time, with scope {@code *}; the
 * events are published by their {@code from} at their {@code at}. Deterministic.
 */
public final class OfflineRunner {
    /** Happenings handled without {@code --until} before the runner gives up on a net that never ends. */
    public static final long MAX_HAPPENINGS = 10_000_000;
    public static final String DISPATCHER = "local/dispatch";
    public static final String OWNER = "local";
    public static final String TOP_ID = "main";

    /** How the top-level instance ended, if it did. */
    public record Outcome(Optional<String> status, Optional<Object> result, Optional<String> error,
                          Optional<String> rejected, double endedAt) {
        public boolean ok() {
            return status.filter("ok"::equals).isPresent();
        }
    }

    private final PetriNet net;
    private final Map<String, Object> args;
    private final NetSource library;
    private final List<EventsFile.Line> events;
    private final Optional<Double> until;
    private final String scope;
    private final List<DispatcherListener> extraListeners = new ArrayList<>();

    public OfflineRunner(PetriNet net, Map<String, Object> args, NetSource library, List<EventsFile.Line> events,
                         Optional<Double> until, String scope) {
        this.net = net;
        this.args = new LinkedHashMap<>(args);
        this.library = library;
        this.events = List.copyOf(events);
        this.until = until;
        this.scope = scope;
    }

    public OfflineRunner listener(DispatcherListener l) {
        extraListeners.add(l);
        return this;
    }

    /** Runs to the end (or {@code until}), writing the trace to {@code trace} when given. */
    public Outcome run(Optional<Writer> trace) {
        VirtualClock clock = new VirtualClock();
        VirtualScheduler scheduler = new VirtualScheduler(clock);
        InMemoryBus bus = new InMemoryBus();
        SerialExecutor loop = new SerialExecutor();
        NetSource nets = ((NetSource) name -> name.equals(net.name()) ? Optional.of(net) : Optional.empty()).orElse(library);
        Dispatcher dispatcher = new Dispatcher(new Dispatcher.Config(DISPATCHER, scope, Map.of("robot", "local"), false),
                bus.client(DISPATCHER), clock, scheduler, loop, nets);
        trace.ifPresent(w -> dispatcher.addListener(new TraceWriter(w, dispatcher)));
        extraListeners.forEach(dispatcher::addListener);
        Outcome[] outcome = {null};
        dispatcher.addListener(new DispatcherListener() {
            @Override
            public void onStatus(StatusEvent e, NetInstance instance) {
                if (e.kind() == StatusKind.ENDED && e.id().equals(TOP_ID) && outcome[0] == null) {
                    outcome[0] = new Outcome(e.status(), e.result(), e.error(), Optional.empty(), e.time());
                }
            }

            @Override
            public void onRejected(String id, String reason, org.robograph.dispatch.bus.BusMessage request) {
                if (id.equals(TOP_ID) && request.from().equals(OWNER) && outcome[0] == null) {
                    outcome[0] = new Outcome(Optional.empty(), Optional.empty(), Optional.empty(), Optional.of(reason), 0);
                }
            }
        });
        Map<String, Object> request = new LinkedHashMap<>();
        request.put("net", net.name());
        request.put("id", TOP_ID);
        request.put("priority", 0);
        request.put("mode", "parallel");
        request.put("args", args);
        dispatcher.request(OWNER, request);
        if (outcome[0] != null && outcome[0].rejected().isPresent()) {
            return outcome[0];
        }
        int[] remaining = {events.size()};
        for (EventsFile.Line line : events) {
            scheduler.scheduleAt(Math.round(line.at() * 1e9), () -> {
                remaining[0]--;
                bus.client(line.from()).publish(line.type(), line.data(), line.to());
            });
        }
        long limit = until.map(u -> Math.round(u * 1e9)).orElse(Long.MAX_VALUE);
        long happenings = 0;
        while (scheduler.nextDue() <= limit) {
            if (outcome[0] != null && remaining[0] == 0) {
                break;
            }
            if (until.isEmpty() && ++happenings > MAX_HAPPENINGS) {
                break;
            }
            scheduler.runNext();
        }
        if (until.isPresent() && outcome[0] == null) {
            scheduler.advanceTo(limit);
        }
        return outcome[0] != null ? outcome[0]
                : new Outcome(Optional.empty(), Optional.empty(), Optional.empty(), Optional.empty(), clock.seconds());
    }
}
