package org.robograph.dispatch;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Collectors;
import org.robograph.dispatch.bus.Bus;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.dispatch.bus.InMemoryBus;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.dispatch.engine.VirtualClock;
import org.robograph.dispatch.engine.VirtualScheduler;
import org.robograph.nets.model.PetriNet;

/** A dispatcher {@code r1/dispatch} on an in-memory bus and virtual time, with a module {@code r1/mod} that records. */
public final class TestRig implements DispatcherListener {
    public final VirtualClock clock = new VirtualClock();
    public final VirtualScheduler scheduler = new VirtualScheduler(clock);
    public final InMemoryBus bus = new InMemoryBus();
    public final SerialExecutor loop = new SerialExecutor();
    public final Map<String, PetriNet> nets = new LinkedHashMap<>();
    public final Dispatcher dispatcher;
    public final Bus module = bus.client("r1/mod");
    public final List<BusMessage> received = new ArrayList<>();
    public final List<StatusEvent> statuses = new ArrayList<>();
    public final List<String> logs = new ArrayList<>();

    public TestRig(PetriNet... initial) {
        for (PetriNet n : initial) {
            nets.put(n.name(), n);
        }
        dispatcher = new Dispatcher(Dispatcher.Config.named("r1/dispatch"), bus.client("r1/dispatch"), clock, scheduler,
                loop, name -> Optional.ofNullable(nets.get(name)));
        dispatcher.addListener(this);
        module.subscribe("*", "*", received::add);
    }

    public TestRig add(PetriNet n) {
        nets.put(n.name(), n);
        return this;
    }

    /** Runs {@code net} as a parallel task owned by {@code r1/mod}. */
    public TestRig run(String net, String id, Object... args) {
        return request(Map.of("net", net, "id", id, "args", map(args)));
    }

    public TestRig request(Map<String, Object> request) {
        module.publish(Dispatcher.RUN, request, Optional.of("r1/dispatch"));
        return this;
    }

    public TestRig requestFrom(String sender, Map<String, Object> request) {
        bus.client(sender).publish(Dispatcher.RUN, request, Optional.of("r1/dispatch"));
        return this;
    }

    public TestRig send(String type, Object... data) {
        module.publish(type, map(data), Optional.empty());
        return this;
    }

    public TestRig sendFrom(String sender, String type, Object... data) {
        bus.client(sender).publish(type, map(data), Optional.empty());
        return this;
    }

    public TestRig advance(double seconds) {
        scheduler.advanceBy(seconds);
        return this;
    }

    public static Map<String, Object> map(Object... kv) {
        Map<String, Object> m = new LinkedHashMap<>();
        for (int i = 0; i + 1 < kv.length; i += 2) {
            m.put((String) kv[i], kv[i + 1]);
        }
        return m;
    }

    public Optional<NetInstance> instance(String id) {
        return dispatcher.instance(id);
    }

    /** Types the module saw, in order, excluding status broadcasts. */
    public List<String> types() {
        return received.stream().map(BusMessage::type).filter(t -> !t.equals(Dispatcher.STATUS)).toList();
    }

    public List<BusMessage> ofType(String type) {
        return received.stream().filter(m -> m.type().equals(type)).toList();
    }

    public Map<String, Object> end(String id) {
        return ofType(Dispatcher.END).stream().map(BusMessage::data).filter(d -> id.equals(d.get("id"))).reduce((a, b) -> b)
                .orElseThrow(() -> new AssertionError("no End_Petri_Net for " + id + "; saw " + types()));
    }

    public Map<String, Object> rejected() {
        return ofType(Dispatcher.REJECTED).stream().map(BusMessage::data).reduce((a, b) -> b)
                .orElseThrow(() -> new AssertionError("no Petri_Net_Rejected; saw " + types()));
    }

    /** Status kinds with ids, e.g. {@code started:a}, {@code fired:a:t1}. */
    public List<String> history() {
        return statuses.stream().map(s -> s.kind().wireName() + ":" + s.id() + s.transition().map(t -> ":" + t).orElse(""))
                .collect(Collectors.toList());
    }

    @Override
    public void onStatus(StatusEvent event, NetInstance instance) {
        statuses.add(event);
    }

    @Override
    public void onLog(NetInstance instance, String text) {
        logs.add(text);
    }
}
