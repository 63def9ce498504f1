package org.robograph.dispatch;

import java.nio.charset.StandardCharsets;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.time.Clock;
import java.time.Instant;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HexFormat;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executor;
import org.robograph.dispatch.bus.Bus;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.dispatch.bus.NamePattern;
import org.robograph.dispatch.engine.CompiledNet;
import org.robograph.dispatch.engine.EndStatus;
import org.robograph.dispatch.engine.Event;
import org.robograph.dispatch.engine.InstanceHost;
import org.robograph.dispatch.engine.InstanceSetupException;
import org.robograph.dispatch.engine.InstanceState;
import org.robograph.dispatch.engine.NetCompileException;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.dispatch.engine.Scheduler;
import org.robograph.dispatch.engine.StatusKind;
import org.robograph.dispatch.engine.TaskInfo;
import org.robograph.dispatch.queue.SerialQueue;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.expr.ExpressionEngine;
import org.robograph.nets.expr.ExpressionException;
import org.robograph.nets.expr.SimpleEvaluationContext;

/**
 * A dispatcher (NET-FORMAT.md "Dispatcher messages"): owns all its instances, the serial slot and the
 * subscriptions, and is driven by one loop ({@link Executor}): a {@link DispatcherThread} in real time, a
 * {@link SerialExecutor} under virtual time. Deterministic given the same events and clock. Messages a
 * step produces for this dispatcher itself are handled after that step, before anything else.
 */
public final class Dispatcher {
    public static final String RUN = "Run_Petri_Net";
    public static final String CANCEL = "Cancel_Petri_Net";
    public static final String ACCEPTED = "Petri_Net_Accepted";
    public static final String REJECTED = "Petri_Net_Rejected";
    public static final String END = "End_Petri_Net";
    public static final String STATUS = "Petri_Net_Status";
    public static final String SNAPSHOT = "Petri_Net_Snapshot";
    /** Query {@code {hash}} answered with {@code {hash, name, xml}}: the canonical XML of a net the snapshot lists. */
    public static final String DEFINITION = "Petri_Net_Definition";

    /** Settings: the name on the bus, the sender scope, read-only globals, whether to broadcast status. */
    public record Config(String name, String scope, Map<String, Object> globals, boolean publishStatus) {
        public Config {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(scope, "scope");
            globals = Map.copyOf(globals);
        }

        /** Scope = the name's namespace, {@code globals.robot} = its first segment. */
        public static Config named(String name) {
            int slash = name.indexOf('/');
            Map<String, Object> g = slash < 0 ? Map.of() : Map.of("robot", name.substring(0, slash));
            return new Config(name, NamePattern.namespaceOf(name), g, true);
        }

        public Config withScope(String s) {
            return new Config(name, s, globals, publishStatus);
        }

        public Config withPublishStatus(boolean p) {
            return new Config(name, scope, globals, p);
        }

        public Config withGlobals(Map<String, Object> g) {
            return new Config(name, scope, g, publishStatus);
        }
    }

    private final Config config;
    private final Bus bus;
    private final Clock clock;
    private final Scheduler scheduler;
    private final Executor loop;
    private final NetSource nets;
    private final List<DispatcherListener> listeners = new CopyOnWriteArrayList<>();
    private final Host host = new Host();

    private final Map<String, NetInstance> instances = new LinkedHashMap<>();
    private final Map<String, Set<NetInstance>> byType = new HashMap<>();
    private final Map<String, Map<String, Bus.Subscription>> subscriptions = new HashMap<>();
    private final Map<String, Integer> typeRefs = new HashMap<>();
    private final SerialQueue<NetInstance> serial = new SerialQueue<>();
    private final ArrayDeque<Runnable> local = new ArrayDeque<>();
    private final Map<String, String> loadedNets = new LinkedHashMap<>();
    private final Map<PetriNet, String> hashes = new HashMap<>();
    private final Map<String, PetriNet> netsByHash = new HashMap<>();
    private final Bus.Subscription querySub;
    private final Bus.Subscription definitionSub;
    private long seq;
    private long generatedIds;
    private boolean draining;

    public Dispatcher(Config config, Bus bus, Clock clock, Scheduler scheduler, Executor loop, NetSource nets) {
        this.config = config;
        this.bus = bus;
        this.clock = clock;
        this.scheduler = scheduler;
        this.loop = loop;
        this.nets = nets;
        for (String type : List.of(RUN, CANCEL, END)) {
            subscribeType(type, "*");
        }
        querySub = bus.serveQueries(SNAPSHOT, q -> snapshotFromAnyThread());
        definitionSub = bus.serveQueries(DEFINITION, this::definitionFromAnyThread);
    }

    public Config config() {
        return config;
    }

    public String name() {
        return config.name();
    }

    public void addListener(DispatcherListener l) {
        listeners.add(l);
    }

    public void removeListener(DispatcherListener l) {
        listeners.remove(l);
    }

    /** Seconds on the dispatcher clock. */
    public double now() {
        Instant i = clock.instant();
        return i.getEpochSecond() + i.getNano() / 1e9;
    }

    // ---- entry points (thread-safe: they hand work to the loop) ----

    /** Hands a message to the loop as if it came from the bus. */
    public void receive(BusMessage m) {
        loop.execute(() -> handle(() -> onMessage(m)));
    }

    /**
     * Starts a task as if {@code requester} had sent {@code Run_Petri_Net} with {@code request}'s fields
     * (net, id, owner, priority, mode, args). Used by the offline runner and tests.
     */
    public void request(String requester, Map<String, Object> request) {
        loop.execute(() -> handle(() -> onRun(BusMessage.to(RUN, requester, name(), request), Optional.empty())));
    }

    /** Runs {@code task} on the loop, then anything it caused for this dispatcher. */
    public void execute(Runnable task) {
        loop.execute(() -> handle(task));
    }

    /** A consistent view of the dispatcher, computed on its loop. */
    public CompletableFuture<Snapshot> snapshot() {
        CompletableFuture<Snapshot> f = new CompletableFuture<>();
        loop.execute(() -> {
            try {
                f.complete(snapshotNow());
            } catch (RuntimeException e) {
                f.completeExceptionally(e);
            }
        });
        return f;
    }

    /** The snapshot, on the loop thread only (tests under virtual time, listeners). */
    public Snapshot snapshotNow() {
        List<Snapshot.InstanceView> views = new ArrayList<>();
        for (NetInstance i : instances.values()) {
            views.add(new Snapshot.InstanceView(i.id(), i.net().name(), hashes.get(i.net()), i.state(),
                    i.markedPlaces(), new LinkedHashMap<>(i.vars()), i.params(), i.task(), i.timerRemainingAll()));
        }
        return new Snapshot(name(), seq, now(), new LinkedHashMap<>(loadedNets), views,
                serial.running().map(NetInstance::id), serial.suspended().stream().map(NetInstance::id).toList(),
                serial.queued().stream().map(NetInstance::id).toList());
    }

    private Map<String, Object> snapshotFromAnyThread() {
        try {
            return snapshot().get(5, java.util.concurrent.TimeUnit.SECONDS).toData();
        } catch (Exception e) {
            return Map.of("error", String.valueOf(e.getMessage()));
        }
    }

    /** The canonical XML of a loaded net, by the content hash the snapshot and statuses give. */
    public CompletableFuture<Optional<Map<String, Object>>> definition(String hash) {
        CompletableFuture<Optional<Map<String, Object>>> f = new CompletableFuture<>();
        loop.execute(() -> f.complete(Optional.ofNullable(netsByHash.get(hash))
                .map(net -> Map.of("hash", hash, "name", net.name(), "xml", NetText.of(net)))));
        return f;
    }

    private Map<String, Object> definitionFromAnyThread(BusMessage query) {
        Object hash = query.data().get("hash");
        if (!(hash instanceof String h)) {
            return Map.of("error", "Petri_Net_Definition needs a string field 'hash'");
        }
        try {
            return definition(h).get(5, java.util.concurrent.TimeUnit.SECONDS)
                    .orElseGet(() -> Map.of("error", "no net with hash '" + h + "' was loaded by " + name()));
        } catch (Exception e) {
            return Map.of("error", String.valueOf(e.getMessage()));
        }
    }

    /** Active instance by id (loop thread). */
    public Optional<NetInstance> instance(String id) {
        return Optional.ofNullable(instances.get(id));
    }

    /** Active instances in start order (loop thread). */
    public List<NetInstance> instances() {
        return List.copyOf(instances.values());
    }

    SerialQueue<NetInstance> serialQueue() {
        return serial;
    }

    /** Stops subscriptions and timers; instances are left as they are (a journal may resume them). */
    public void close() {
        querySub.close();
        definitionSub.close();
        subscriptions.values().forEach(m -> m.values().forEach(Bus.Subscription::close));
        subscriptions.clear();
    }

    // ---- the loop ----

    private void handle(Runnable work) {
        work.run();
        drainLocal();
        if (!draining) {
            for (DispatcherListener l : listeners) {
                l.onSettled(this);
            }
        }
    }

    private void drainLocal() {
        if (draining) {
            return;
        }
        draining = true;
        try {
            Runnable r;
            while ((r = local.poll()) != null) {
                r.run();
            }
        } finally {
            draining = false;
        }
    }

    private void onMessage(BusMessage m) {
        if (m.from().equals(name())) {
            return;
        }
        boolean addressed = m.to().map(to -> NamePattern.matches(to, name())).orElse(false);
        if (m.to().isPresent() && !addressed) {
            return;
        }
        boolean inScope = addressed || NamePattern.matches(config.scope(), m.from());
        if (m.type().equals(RUN) || m.type().equals(CANCEL)) {
            if (!inScope) {
                return;
            }
            if (m.type().equals(RUN)) {
                onRun(m, Optional.empty());
            } else {
                onCancel(m);
            }
            return;
        }
        deliver(m, inScope);
    }

    /** One step: the message reaches the instances running when it begins. */
    private void deliver(BusMessage m, boolean inScope) {
        Set<NetInstance> interested = byType.get(m.type());
        if (interested == null || interested.isEmpty()) {
            return;
        }
        NetInstance[] recipients = new NetInstance[interested.size()];
        int n = 0;
        for (NetInstance i : interested) {
            if (i.state() == InstanceState.RUNNING) {
                recipients[n++] = i;
            }
        }
        if (n == 0) {
            return;
        }
        for (DispatcherListener l : listeners) {
            l.onReceived(m);
        }
        Event.Message event = new Event.Message(m, inScope);
        for (int k = 0; k < n; k++) {
            NetInstance i = recipients[k];
            i.step(event);
            afterStep(i);
        }
    }

    private void afterStep(NetInstance i) {
        if (i.isEnded() && instances.get(i.id()) == i) {
            finish(i);
        }
    }

    // ---- requests ----

    private void onRun(BusMessage m, Optional<NetInstance> parent) {
        for (DispatcherListener l : listeners) {
            l.onReceived(m);
        }
        Map<String, Object> d = m.data();
        Object idValue = d.get("id");
        String id = idValue instanceof String s && !s.isBlank() ? s : null;
        String reason = null;
        Object netName = d.get("net");
        PetriNet net = null;
        CompiledNet compiled = null;
        if (idValue != null && id == null) {
            reason = "'id' must be a non-empty string";
        } else if (!(netName instanceof String)) {
            reason = "missing 'net'";
        } else {
            net = nets.find((String) netName).orElse(null);
            if (net == null) {
                reason = "unknown net '" + netName + "'";
            } else {
                try {
                    compiled = CompiledNet.of(net);
                } catch (NetCompileException | IllegalArgumentException e) {
                    reason = "net '" + netName + "': " + e.getMessage();
                }
            }
        }
        if (id == null) {
            id = generateId(netName instanceof String s ? s : "task");
        }
        Object owner = d.getOrDefault("owner", m.from());
        Object priority = d.getOrDefault("priority", 0);
        Object mode = d.getOrDefault("mode", "parallel");
        Object args = d.getOrDefault("args", Map.of());
        if (reason == null && !(owner instanceof String)) {
            reason = "'owner' must be a string";
        }
        if (reason == null && !org.robograph.nets.model.ValueType.INTEGER.accepts(priority)) {
            reason = "'priority' must be an integer, got " + priority;
        }
        Optional<RunMode> runMode = mode instanceof String s ? RunMode.fromXmlName(s) : Optional.empty();
        if (reason == null && runMode.isEmpty()) {
            reason = "'mode' must be 'serial' or 'parallel', got " + mode;
        }
        if (reason == null && !(args instanceof Map<?, ?>)) {
            reason = "'args' must be a map";
        }
        if (reason == null && parent.isPresent() && parent.get().isEnded()) {
            reason = "parent '" + parent.get().id() + "' has ended";
        }
        NetInstance existing = instances.get(id);
        if (reason == null && existing != null) {
            if (parent.isPresent() && existing.task().parent().equals(Optional.of(parent.get().id()))
                    && existing.net().equals(net)) {
                reply(m, ACCEPTED, Map.of("id", id, "queued", 0));
                return;
            }
            reason = "id '" + id + "' is in use";
        }
        Map<String, Object> params = null;
        if (reason == null) {
            @SuppressWarnings("unchecked")
            Map<String, Object> a = (Map<String, Object>) args;
            ParamCheck check = checkParams(net, a);
            reason = check.reason;
            params = check.params;
        }
        NetInstance instance = null;
        if (reason == null) {
            TaskInfo task = new TaskInfo((String) owner, m.from(), ((Number) priority).intValue(), runMode.get(),
                    parent.map(NetInstance::id));
            try {
                instance = new NetInstance(id, compiled, task, params, host);
            } catch (InstanceSetupException e) {
                reason = "net '" + netName + "': " + e.getMessage();
            }
        }
        if (reason != null) {
            for (DispatcherListener l : listeners) {
                l.onRejected(id, reason, m);
            }
            Map<String, Object> r = new LinkedHashMap<>();
            r.put("id", id);
            r.put("net", netName);
            r.put("reason", reason);
            reply(m, REJECTED, r);
            return;
        }
        noteLoaded(net);
        instances.put(id, instance);
        if (parent.isPresent() && parent.get().state() != InstanceState.RUNNING) {
            // the parent was suspended before its request got here: the child starts when the parent resumes
            reply(m, ACCEPTED, Map.of("id", id, "queued", 0));
            return;
        }
        if (parent.isPresent() || instance.task().mode() == RunMode.PARALLEL) {
            reply(m, ACCEPTED, Map.of("id", id, "queued", 0));
            startInstance(instance);
            return;
        }
        SerialQueue.Admission<NetInstance> admission = serial.submit(instance, instance.task().priority());
        if (admission instanceof SerialQueue.Admission.Queued<NetInstance> q) {
            reply(m, ACCEPTED, Map.of("id", id, "queued", q.position()));
            status(StatusKind.QUEUED, instance, -1, q.position());
            return;
        }
        reply(m, ACCEPTED, Map.of("id", id, "queued", 0));
        if (admission instanceof SerialQueue.Admission.Preempt<NetInstance> p) {
            suspendTree(p.preempted());
        }
        startInstance(instance);
    }

    private record ParamCheck(String reason, Map<String, Object> params) {
    }

    /** Every declared parameter given with the right type or defaulted; nothing undeclared. */
    private static ParamCheck checkParams(PetriNet net, Map<String, Object> args) {
        for (String given : args.keySet()) {
            if (net.parameter(given).isEmpty()) {
                return new ParamCheck("unknown parameter '" + given + "' for net '" + net.name() + "'", null);
            }
        }
        Map<String, Object> params = new LinkedHashMap<>();
        for (Parameter p : net.parameters()) {
            Object v;
            if (args.containsKey(p.name())) {
                v = args.get(p.name());
            } else if (p.defaultValue().isPresent()) {
                try {
                    v = ExpressionEngine.shared().compile(p.defaultValue().get().source()).evaluate(new SimpleEvaluationContext());
                } catch (ExpressionException e) {
                    return new ParamCheck("parameter '" + p.name() + "': default: " + e.getMessage(), null);
                }
            } else {
                return new ParamCheck("missing parameter '" + p.name() + "' (" + p.type().xmlName() + ")", null);
            }
            if (!p.type().accepts(v)) {
                return new ParamCheck("parameter '" + p.name() + "' must be " + p.type().xmlName() + ", got "
                        + (v == null ? "null" : v.getClass().getSimpleName() + " " + v), null);
            }
            params.put(p.name(), v);
        }
        return new ParamCheck(null, params);
    }

    private String generateId(String net) {
        String id;
        do {
            id = net + "-" + (++generatedIds);
        } while (instances.containsKey(id));
        return id;
    }

    private void onCancel(BusMessage m) {
        for (DispatcherListener l : listeners) {
            l.onReceived(m);
        }
        Object idValue = m.data().get("id");
        Object priority = m.data().get("priority");
        String reason = String.valueOf(m.data().getOrDefault("reason", "cancelled by " + m.from()));
        String refusal = null;
        NetInstance target = idValue instanceof String s ? instances.get(s) : null;
        if (!(idValue instanceof String)) {
            refusal = "missing 'id'";
        } else if (target == null) {
            refusal = "no task '" + idValue + "'";
        } else if (!m.from().equals(target.task().owner())
                && !(priority instanceof Number n && n.intValue() > target.task().priority())) {
            refusal = "'" + m.from() + "' is not the owner of '" + idValue + "' and priority "
                    + (priority == null ? "(none)" : priority) + " is not above " + target.task().priority();
        }
        if (refusal != null) {
            String id = String.valueOf(idValue);
            for (DispatcherListener l : listeners) {
                l.onRejected(id, refusal, m);
            }
            Map<String, Object> r = new LinkedHashMap<>();
            r.put("id", idValue);
            r.put("reason", refusal);
            reply(m, REJECTED, r);
            return;
        }
        cancelTree(target, reason);
    }

    private void reply(BusMessage request, String type, Map<String, Object> data) {
        if (request.from().equals(name())) {
            BusMessage msg = BusMessage.to(type, name(), name(), data);
            local.add(() -> deliver(msg, true));
            return;
        }
        BusMessage msg = BusMessage.to(type, name(), request.from(), data);
        publishRaw(msg, Optional.empty());
    }

    private void publishRaw(BusMessage m, Optional<NetInstance> cause) {
        for (DispatcherListener l : listeners) {
            l.onPublished(m, cause);
        }
        bus.publish(m.type(), m.data(), m.to());
    }

    // ---- life cycle of instances ----

    private void startInstance(NetInstance i) {
        subscribeInstance(i);
        i.start();
        afterStep(i);
    }

    private void suspendTree(NetInstance i) {
        if (i.state() != InstanceState.RUNNING) {
            return;
        }
        i.suspend();
        status(StatusKind.SUSPENDED, i, -1, 0);
        for (NetInstance child : childrenOf(i)) {
            suspendTree(child);
        }
    }

    private void resumeTree(NetInstance i) {
        if (i.state() != InstanceState.SUSPENDED) {
            return;
        }
        List<NetInstance> children = childrenOf(i);
        i.resume();
        afterStep(i);
        for (NetInstance child : children) {
            if (instances.get(child.id()) != child || i.state() != InstanceState.RUNNING) {
                continue;
            }
            if (child.state() == InstanceState.QUEUED) {
                startInstance(child);
            } else {
                resumeTree(child);
            }
        }
    }

    private List<NetInstance> childrenOf(NetInstance parent) {
        List<NetInstance> out = new ArrayList<>();
        Optional<String> pid = Optional.of(parent.id());
        for (NetInstance i : instances.values()) {
            if (i.task().parent().equals(pid)) {
                out.add(i);
            }
        }
        return out;
    }

    private void cancelTree(NetInstance i, String reason) {
        i.cancel(reason);
        finish(i);
    }

    /** An instance ended: children die, subscriptions drop, the requester hears, the serial slot moves on. */
    private void finish(NetInstance i) {
        if (instances.get(i.id()) != i) {
            return;
        }
        boolean wasQueued = serial.isQueued(i);
        instances.remove(i.id());
        unsubscribeInstance(i);
        for (NetInstance child : childrenOf(i)) {
            child.cancel("parent '" + i.id() + "' ended");
            finish(child);
        }
        if (wasQueued) {
            status(StatusKind.DEQUEUED, i, -1, 0);
        }
        status(StatusKind.ENDED, i, -1, 0);
        Map<String, Object> end = new LinkedHashMap<>();
        end.put("id", i.id());
        end.put("net", i.net().name());
        end.put("status", i.endStatus().orElse(EndStatus.ERROR).wireName());
        end.put("result", i.result().orElse(null));
        end.put("error", i.error().orElse(null));
        String requester = i.task().requester();
        if (requester.equals(name())) {
            BusMessage msg = BusMessage.to(END, name(), name(), end);
            publishRaw(BusMessage.of(END, name(), end), Optional.of(i));
            local.add(() -> deliver(msg, true));
        } else {
            publishRaw(BusMessage.to(END, name(), requester, end), Optional.of(i));
        }
        if (serial.isRunning(i)) {
            serial.release(i).ifPresent(next -> {
                if (next instanceof SerialQueue.Next.Resume<NetInstance> r) {
                    resumeTree(r.task());
                } else if (next instanceof SerialQueue.Next.Start<NetInstance> s) {
                    status(StatusKind.DEQUEUED, s.task(), -1, 0);
                    startInstance(s.task());
                }
            });
        } else {
            serial.remove(i);
        }
    }

    // ---- subscriptions ----

    private void subscribeInstance(NetInstance i) {
        CompiledNet c = i.compiledNet();
        for (String type : c.listenedTypes()) {
            byType.computeIfAbsent(type, k -> new LinkedHashSet<>()).add(i);
            int refs = typeRefs.merge(type, 1, Integer::sum);
            if (refs == 1) {
                subscribeType(type, config.scope());
            }
            for (String from : c.fromPatterns(type)) {
                int r = typeRefs.merge(type + "\u0000" + from, 1, Integer::sum);
                if (r == 1) {
                    subscribeType(type, from);
                }
            }
        }
        if (!c.listenedTypes().contains(END)) {
            // a parent hears its children's End_Petri_Net only through its own triggers; nothing to add
            return;
        }
    }

    private void unsubscribeInstance(NetInstance i) {
        CompiledNet c = i.compiledNet();
        for (String type : c.listenedTypes()) {
            Set<NetInstance> set = byType.get(type);
            if (set != null) {
                set.remove(i);
            }
            if (typeRefs.merge(type, -1, Integer::sum) == 0) {
                typeRefs.remove(type);
                unsubscribeType(type, config.scope());
            }
            for (String from : c.fromPatterns(type)) {
                String key = type + "\u0000" + from;
                if (typeRefs.merge(key, -1, Integer::sum) == 0) {
                    typeRefs.remove(key);
                    unsubscribeType(type, from);
                }
            }
        }
    }

    private void subscribeType(String type, String from) {
        Map<String, Bus.Subscription> byFrom = subscriptions.computeIfAbsent(type, k -> new LinkedHashMap<>());
        if (byFrom.containsKey(from)) {
            return;
        }
        byFrom.put(from, bus.subscribe(type, from, m -> loop.execute(() -> {
            if (firstMatching(m) == from) {
                handle(() -> onMessage(m));
            }
        })));
    }

    /** With overlapping subscriptions a message may arrive more than once: only the first matching one counts. */
    private String firstMatching(BusMessage m) {
        Map<String, Bus.Subscription> byFrom = subscriptions.get(m.type());
        if (byFrom == null) {
            return null;
        }
        for (String from : byFrom.keySet()) {
            if (NamePattern.matches(from, m.from())) {
                return from;
            }
        }
        return null;
    }

    private void unsubscribeType(String type, String from) {
        if (List.of(RUN, CANCEL, END).contains(type) && from.equals("*")) {
            return;
        }
        Map<String, Bus.Subscription> byFrom = subscriptions.get(type);
        if (byFrom == null) {
            return;
        }
        Bus.Subscription s = byFrom.remove(from);
        if (s != null) {
            s.close();
        }
        if (byFrom.isEmpty()) {
            subscriptions.remove(type);
        }
    }

    // ---- status ----

    private void status(StatusKind kind, NetInstance i, int transition, int position) {
        long s = ++seq;
        if (listeners.isEmpty() && !config.publishStatus()) {
            return;
        }
        Optional<String> t = transition < 0 ? Optional.empty() : Optional.of(i.compiledNet().rule().transitionId(transition));
        boolean ended = kind == StatusKind.ENDED;
        StatusEvent e = new StatusEvent(name(), s, now(), kind, i.id(), i.net().name(), t, i.markedPlaces(),
                i.takeChangedVars(), ended ? i.endStatus().map(EndStatus::wireName) : Optional.empty(),
                ended ? i.result() : Optional.empty(), ended ? i.error() : Optional.empty(), position);
        for (DispatcherListener l : listeners) {
            l.onStatus(e, i);
        }
        if (config.publishStatus()) {
            bus.publish(STATUS, e.toData(), Optional.empty());
        }
    }

    /** Current per-dispatcher status sequence number. */
    public long seq() {
        return seq;
    }

    /** Restores the sequence after recovery so numbers keep increasing. */
    void restoreSeq(long s) {
        seq = Math.max(seq, s);
    }

    private void noteLoaded(PetriNet net) {
        String hash = hashes.get(net);
        if (hash == null) {
            hash = contentHash(net);
            hashes.put(net, hash);
        }
        if (!loadedNets.containsKey(hash)) {
            loadedNets.put(hash, net.name());
            netsByHash.put(hash, net);
            for (DispatcherListener l : listeners) {
                l.onNetLoaded(net, hash);
            }
        }
    }

    /** SHA-256 over the net's canonical text. */
    public static String contentHash(PetriNet net) {
        try {
            MessageDigest md = MessageDigest.getInstance("SHA-256");
            return HexFormat.of().formatHex(md.digest(NetText.of(net).getBytes(StandardCharsets.UTF_8))).substring(0, 16);
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException(e);
        }
    }

    // ---- restoring (journal) ----

    /**
     * Puts back journalled instances (loop thread, before anything else runs): running ones resume (their
     * timers continue, the entry actions of their marked places run again), suspended ones wait paused,
     * queued ones wait in the queue. Parents must come before their children.
     */
    public void restore(List<Restored> saved, long savedSeq, List<String> suspendedOrder, List<String> queuedOrder) {
        restoreSeq(savedSeq);
        List<Runnable> resumes = new ArrayList<>();
        for (Restored r : saved) {
            NetInstance i = NetInstance.restore(r.id(), CompiledNet.of(r.net()), r.task(), r.params(), r.vars(),
                    r.marking(), host);
            noteLoaded(r.net());
            instances.put(r.id(), i);
            switch (r.state()) {
                case RUNNING -> {
                    if (r.task().parent().isEmpty() && r.task().mode() == RunMode.SERIAL) {
                        serial.restoreRunning(i, r.task().priority());
                    }
                    resumes.add(() -> {
                        subscribeInstance(i);
                        i.resumeRestored(r.timers());
                        afterStep(i);
                    });
                }
                case SUSPENDED -> {
                    subscribeInstance(i);
                    i.restoreSuspended(r.timers());
                }
                case QUEUED -> {
                }
                default -> instances.remove(r.id());
            }
        }
        for (int k = suspendedOrder.size() - 1; k >= 0; k--) {
            NetInstance i = instances.get(suspendedOrder.get(k));
            if (i != null && i.task().parent().isEmpty()) {
                serial.restoreSuspended(i, i.task().priority());
            }
        }
        for (String id : queuedOrder) {
            NetInstance i = instances.get(id);
            if (i != null) {
                serial.restoreQueued(i, i.task().priority());
            }
        }
        resumes.forEach(Runnable::run);
    }

    /** One journalled instance. */
    public record Restored(String id, PetriNet net, TaskInfo task, InstanceState state, Map<String, Object> params,
                           Map<String, Object> vars, long[] marking, Map<String, Double> timers) {
    }

    // ---- what instances ask ----

    private final class Host implements InstanceHost {
        @Override
        public double now() {
            return Dispatcher.this.now();
        }

        @Override
        public Map<String, Object> globals() {
            return config.globals();
        }

        @Override
        public Scheduler.Cancellable schedule(long delayNanos, Runnable onDue) {
            return scheduler.schedule(delayNanos, () -> handle(onDue));
        }

        @Override
        public void timerDue(NetInstance instance, String name, Object token) {
            if (instance.state() == InstanceState.RUNNING && instance.isCurrentTimer(name, token)
                    && instances.get(instance.id()) == instance) {
                instance.step(new Event.TimerExpired(name));
                afterStep(instance);
            }
        }

        @Override
        public void publish(NetInstance instance, String type, Map<String, Object> data, Optional<String> to) {
            BusMessage m = new BusMessage(type, name(), to, data);
            publishRaw(m, Optional.of(instance));
            Set<NetInstance> interested = byType.get(type);
            if (interested != null && !interested.isEmpty()
                    && to.map(t -> NamePattern.matches(t, name())).orElse(true)) {
                local.add(() -> deliver(m, true));
            }
        }

        @Override
        public void run(NetInstance instance, String net, Optional<String> id, Optional<String> to, RunMode mode,
                        int priority, Map<String, Object> args) {
            Map<String, Object> d = new LinkedHashMap<>();
            d.put("net", net);
            id.ifPresent(v -> d.put("id", v));
            d.put("priority", priority);
            d.put("mode", mode.xmlName());
            d.put("args", args);
            if (to.isPresent() && !to.get().equals(name())) {
                publishRaw(BusMessage.to(RUN, name(), to.get(), d), Optional.of(instance));
                return;
            }
            if (to.isEmpty()) {
                d.put("parent", instance.id());
            }
            BusMessage m = BusMessage.to(RUN, name(), name(), d);
            for (DispatcherListener l : listeners) {
                l.onPublished(m, Optional.of(instance));
            }
            Optional<NetInstance> parent = to.isEmpty() ? Optional.of(instance) : Optional.empty();
            local.add(() -> onRun(m, parent));
        }

        @Override
        public void cancel(NetInstance instance, String id) {
            Map<String, Object> d = new LinkedHashMap<>();
            d.put("id", id);
            d.put("priority", instance.task().priority());
            d.put("reason", "cancelled by '" + instance.id() + "'");
            BusMessage m = BusMessage.to(CANCEL, name(), name(), d);
            for (DispatcherListener l : listeners) {
                l.onPublished(m, Optional.of(instance));
            }
            local.add(() -> onCancel(m));
        }

        @Override
        public void log(NetInstance instance, String text) {
            for (DispatcherListener l : listeners) {
                l.onLog(instance, text);
            }
        }

        @Override
        public void changed(NetInstance instance, StatusKind kind, int transition) {
            status(kind, instance, transition, 0);
        }
    }
}
