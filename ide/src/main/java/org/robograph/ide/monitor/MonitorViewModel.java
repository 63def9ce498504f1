package org.robograph.ide.monitor;

import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.Executor;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import javafx.collections.ObservableMap;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.client.Reply;
import org.robograph.jipc.protocol.ServerFrame;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/**
 * The monitor without a toolkit: connects to a broker, follows {@code Petri_Net_Status} of every
 * dispatcher, asks each dispatcher it finds (from the catalog: publishers of the dispatcher types; or
 * from the first status it sends) for its {@code Petri_Net_Snapshot} so that attaching late shows the true
 * state, and fetches each net's XML with {@code Petri_Net_Definition}. Everything from the broker reaches
 * the state through {@code ui} (the view passes {@code Platform::runLater}, tests a serial executor).
 */
public final class MonitorViewModel implements AutoCloseable {
    static final String STATUS = "Petri_Net_Status";
    static final String END = "End_Petri_Net";
    static final String SNAPSHOT = "Petri_Net_Snapshot";
    static final String DEFINITION = "Petri_Net_Definition";
    private static final Duration QUERY_TIMEOUT = Duration.ofSeconds(10);

    private final Executor ui;
    private final ObservableList<MonitoredInstance> instances = FXCollections.observableArrayList();
    private final ObservableMap<String, DispatcherQueue> queues = FXCollections.observableHashMap();
    private final ObservableList<String> dispatchers = FXCollections.observableArrayList();
    private final StringProperty status = new SimpleStringProperty("Not connected.");
    private final Map<String, MonitoredInstance> byKey = new LinkedHashMap<>();
    private final Map<String, PetriNet> nets = new HashMap<>();
    private final Map<String, String> hashByName = new HashMap<>();
    private final Set<String> definitionsAsked = new HashSet<>();
    private final Set<String> snapshotInFlight = new HashSet<>();
    private final Set<String> snapshotAgain = new HashSet<>();
    private final Map<String, Long> lastSeq = new HashMap<>();
    private final SeenMessages seen = new SeenMessages();
    private final StringProperty actionResult = new SimpleStringProperty("");
    private final List<java.util.function.Consumer<List<ServerFrame.CatalogEntry>>> catalogListeners = new ArrayList<>();
    private JipcClient client;
    private OperatorActions actions;
    private String connectedTo = "no broker";

    private final BrokerSettingsForm settings;

    /** Settings kept in memory only (tests, tools). */
    public MonitorViewModel(Executor ui) {
        this(ui, BrokerSettingsStore.inMemory());
    }

    /** {@code settings}: where the address, name and token are remembered across sessions. */
    public MonitorViewModel(Executor ui, BrokerSettingsStore settings) {
        this.ui = ui;
        this.settings = new BrokerSettingsForm(settings);
    }

    /** Called on the UI executor with the broker's catalog after each connect (the editor's palette). */
    public void onCatalog(java.util.function.Consumer<List<ServerFrame.CatalogEntry>> listener) {
        catalogListeners.add(listener);
    }

    /** {@code name@host:port} of the last connect, for messages. */
    public String connectedTo() {
        return connectedTo;
    }

    /** The connect bar's fields, filled from the remembered settings. */
    public BrokerSettingsForm settings() {
        return settings;
    }

    /** Connects with the connect bar's fields and remembers them for the next session. */
    public CompletableFuture<Void> connectWithSettings() {
        BrokerSettings s;
        try {
            s = settings.remember();
        } catch (java.io.UncheckedIOException e) {
            ui.execute(() -> status.set(e.getMessage()));
            s = new BrokerSettings(settings.addressProperty().get(), settings.nameProperty().get(),
                    settings.tokenProperty().get());
        }
        return connect(s.address(), s.name(), s.tokenIfAny());
    }

    /** {@code host:port} as typed or given to {@code --monitor}; a bad address sets the status. */
    public CompletableFuture<Void> connect(String hostPort, String name, Optional<String> token) {
        int colon = hostPort.lastIndexOf(':');
        try {
            return connect(hostPort.substring(0, colon), Integer.parseInt(hostPort.substring(colon + 1)), name, token);
        } catch (RuntimeException e) {
            ui.execute(() -> status.set("Not a host:port: '" + hostPort + "'"));
            return CompletableFuture.failedFuture(e);
        }
    }

    /** Connects and starts following; completes when connected and subscribed. */
    public CompletableFuture<Void> connect(String host, int port, String name, Optional<String> token) {
        close();
        JipcClient.Builder b = JipcClient.builder().address(host, port).name(name);
        token.ifPresent(b::token);
        client = b.build();
        actions = new OperatorActions(client, ui);
        connectedTo = name + "@" + host + ":" + port;
        ui.execute(() -> status.set("Connecting to " + host + ":" + port + " as " + name + "..."));
        return client.connect().whenComplete((ok, err) -> {
            if (err != null) {
                ui.execute(() -> status.set("Cannot connect to " + host + ":" + port + ": " + err.getMessage()));
            }
        }).thenRun(() -> {
            client.subscribe(STATUS, m -> ui.execute(() -> onStatus(m)));
            client.subscribe(END, m -> ui.execute(() -> onEnd(m)));
            actions.listen();
            // when each type was last seen, for "why isn't it firing?" (kept off the UI thread)
            client.subscribe("*", m -> seen.note(new SeenMessage(m.type(), m.from(), Instant.ofEpochMilli(m.timestamp()),
                    m.data())));
            ui.execute(() -> status.set("Connected to " + host + ":" + port + " as " + name + "."));
            client.catalog().thenAccept(entries -> ui.execute(() -> {
                catalogListeners.forEach(l -> l.accept(entries));
                for (var e : entries) {
                    if (e.type().equals(STATUS) || e.type().equals(SNAPSHOT)) {
                        e.publishers().forEach(this::attach);
                        e.subscribers().stream().filter(s -> e.type().equals(SNAPSHOT)).forEach(this::attach);
                    }
                }
            }));
        });
    }

    public ObservableList<MonitoredInstance> instances() {
        return instances;
    }

    public ObservableMap<String, DispatcherQueue> queues() {
        return queues;
    }

    public ObservableList<String> dispatchers() {
        return dispatchers;
    }

    public StringProperty statusProperty() {
        return status;
    }

    /** What became of the last operator action (accepted, rejected with the reason, refused by the broker). */
    public StringProperty actionResultProperty() {
        return actionResult;
    }

    /**
     * Cancels a task: {@code Cancel_Petri_Net} to its dispatcher; {@code priority} outranks a task the
     * monitor does not own. Completes with the outcome, also shown in {@link #actionResultProperty()}.
     */
    public CompletableFuture<OperatorActions.Outcome> cancelTask(MonitoredInstance instance, Optional<Integer> priority) {
        if (actions == null) {
            return CompletableFuture.completedFuture(report(new OperatorActions.Outcome(false, "Not connected.")));
        }
        actionResult.set("Cancelling '" + instance.id() + "' on " + instance.dispatcher() + "...");
        return actions.cancel(instance.dispatcher(), TaskRequests.cancel(instance.id(), priority,
                "cancelled by the operator (" + client.name() + ")")).thenApply(this::report);
    }

    /**
     * Starts a task: {@code Run_Petri_Net} to a dispatcher with the arguments as typed
     * ({@link TaskRequests#parseArgs}); a blank id gets a fresh one. Completes with the outcome.
     */
    public CompletableFuture<OperatorActions.Outcome> startTask(String dispatcher, String net, String id, String args,
                                                                int priority, String mode) {
        if (actions == null) {
            return CompletableFuture.completedFuture(report(new OperatorActions.Outcome(false, "Not connected.")));
        }
        Map<String, Object> parsed;
        try {
            parsed = TaskRequests.parseArgs(args);
        } catch (IllegalArgumentException e) {
            return CompletableFuture.completedFuture(report(new OperatorActions.Outcome(false,
                    "Arguments not understood: " + e.getMessage())));
        }
        String taskId = id == null || id.isBlank() ? actions.newId() : id.strip();
        actionResult.set("Starting " + net + " '" + taskId + "' on " + dispatcher + "...");
        return actions.start(dispatcher, TaskRequests.run(net, taskId, parsed, priority, mode)).thenApply(this::report);
    }

    private OperatorActions.Outcome report(OperatorActions.Outcome o) {
        actionResult.set(o.text());
        return o;
    }

    /** The names of the nets the dispatchers reported loaded (for the start form). */
    public List<String> knownNets() {
        return hashByName.keySet().stream().sorted().toList();
    }

    public Optional<MonitoredInstance> instance(String dispatcher, String id) {
        return Optional.ofNullable(byKey.get(dispatcher + " " + id));
    }

    /** The net of a hash, once its definition arrived. */
    public Optional<PetriNet> net(String hash) {
        return Optional.ofNullable(nets.get(hash));
    }

    /** Starts following a dispatcher: asks its snapshot (once at a time; again if asked meanwhile). */
    void attach(String dispatcher) {
        if (dispatcher == null || dispatcher.isEmpty()) {
            return;
        }
        if (!dispatchers.contains(dispatcher)) {
            dispatchers.add(dispatcher);
        }
        if (!snapshotInFlight.add(dispatcher)) {
            snapshotAgain.add(dispatcher);
            return;
        }
        query(SNAPSHOT, Map.of(), dispatcher).whenComplete((r, err) -> ui.execute(() -> {
            snapshotInFlight.remove(dispatcher);
            if (err != null) {
                status.set("No snapshot from " + dispatcher + ": " + err.getMessage());
            } else {
                applySnapshot(dispatcher, r);
            }
            if (snapshotAgain.remove(dispatcher)) {
                attach(dispatcher);
            }
        }));
    }

    /** A query that fails as a future, also when the client is already closed (events still queued for the UI). */
    private CompletableFuture<Reply> query(String type, Map<String, ?> data, String to) {
        try {
            return client.query(type, data, to, QUERY_TIMEOUT);
        } catch (RuntimeException e) {
            return CompletableFuture.failedFuture(e);
        }
    }

    @SuppressWarnings("unchecked")
    private void applySnapshot(String dispatcher, Reply r) {
        Map<String, Object> d = r.data();
        long seq = number(d.get("seq"));
        double time = d.get("time") instanceof Number n ? n.doubleValue() : 0;
        long wall = System.currentTimeMillis();
        if (d.get("nets") instanceof Map<?, ?> m) {
            m.forEach((h, n) -> {
                hashByName.put(String.valueOf(n), String.valueOf(h));
                askDefinition(dispatcher, String.valueOf(h));
            });
        }
        if (seq >= lastSeq.getOrDefault(dispatcher, -1L)) {
            lastSeq.put(dispatcher, seq);
            byKey.values().removeIf(i -> i.dispatcher().equals(dispatcher) && !i.state().startsWith("ended"));
            for (Object o : (List<Object>) d.getOrDefault("instances", List.of())) {
                Map<String, Object> i = (Map<String, Object>) o;
                String id = String.valueOf(i.get("id"));
                MonitoredInstance before = byKey.get(dispatcher + " " + id);
                put(new MonitoredInstance(dispatcher, id, String.valueOf(i.get("net")), String.valueOf(i.get("hash")),
                        String.valueOf(i.get("state")), strings(i.get("marking")), (Map<String, Object>) i.getOrDefault("vars",
                        Map.of()), before == null ? Optional.empty() : before.lastFired(),
                        String.valueOf(i.get("owner")), (int) number(i.get("priority")), seq,
                        (Map<String, Object>) i.getOrDefault("params", Map.of()), timers(i.get("timers")), time, time, wall));
            }
        }
        queues.put(dispatcher, new DispatcherQueue(dispatcher, d.get("serial") == null ? "" : String.valueOf(d.get("serial")),
                strings(d.get("suspended")), strings(d.get("queued")), seq));
        publish();
    }

    private void askDefinition(String dispatcher, String hash) {
        if (nets.containsKey(hash) || !definitionsAsked.add(hash)) {
            return;
        }
        query(DEFINITION, Map.of("hash", hash), dispatcher).whenComplete((r, err) -> ui.execute(() -> {
            if (err != null || !(r.data().get("xml") instanceof String xml)) {
                definitionsAsked.remove(hash);
                status.set("No definition of net " + hash + " from " + dispatcher);
                return;
            }
            nets.put(hash, NetReader.read(xml, dispatcher + " net " + hash));
            publish();
        }));
    }

    @SuppressWarnings("unchecked")
    private void onStatus(Message m) {
        Map<String, Object> d = m.data();
        String dispatcher = String.valueOf(d.getOrDefault("dispatcher", m.from()));
        long seq = number(d.get("seq"));
        if (!dispatchers.contains(dispatcher)) {
            attach(dispatcher);
        }
        if (seq <= lastSeq.getOrDefault(dispatcher, -1L)) {
            return;
        }
        lastSeq.put(dispatcher, seq);
        String id = String.valueOf(d.get("id"));
        String kind = String.valueOf(d.get("kind"));
        MonitoredInstance before = byKey.get(dispatcher + " " + id);
        String net = String.valueOf(d.get("net"));
        String hash = before != null ? before.hash() : hashByName.getOrDefault(net, "");
        Map<String, Object> vars = new LinkedHashMap<>(before == null ? Map.of() : before.vars());
        if (d.get("vars") instanceof Map<?, ?> v) {
            vars.putAll((Map<String, Object>) v);
        }
        String state = switch (kind) {
            case "started", "resumed", "fired" -> "running";
            case "ended" -> "ended:" + d.get("status");
            default -> kind;
        };
        Optional<String> fired = kind.equals("fired") ? Optional.ofNullable((String) d.get("transition"))
                : before == null || kind.equals("started") ? Optional.empty() : before.lastFired();
        double time = d.get("time") instanceof Number n ? n.doubleValue() : before == null ? 0 : before.clock();
        put(new MonitoredInstance(dispatcher, id, net, hash, state, strings(d.get("marking")), vars, fired,
                before == null ? "" : before.owner(), before == null ? 0 : before.priority(), seq,
                before == null ? Map.of() : before.params(), before == null ? Map.of() : before.timers(),
                before == null ? time : before.timersAt(), time, System.currentTimeMillis()));
        if (kind.equals("ended")) {
            actions.onEnded(dispatcher, id, String.valueOf(d.get("status")));
        }
        if (!kind.equals("fired") || hash.isEmpty()) {
            attach(dispatcher); // queue, owner, priority and new nets come with the snapshot
        }
        publish();
    }

    private void onEnd(Message m) {
        status.set("End_Petri_Net " + m.data().get("id") + ": " + m.data().get("status"));
    }

    private void put(MonitoredInstance i) {
        byKey.put(i.key(), i);
    }

    private void publish() {
        instances.setAll(new ArrayList<>(byKey.values()));
    }

    private static long number(Object o) {
        return o instanceof Number n ? n.longValue() : 0;
    }

    private static List<String> strings(Object o) {
        if (o instanceof List<?> l) {
            return l.stream().map(String::valueOf).toList();
        }
        return o == null ? List.of() : List.of(String.valueOf(o));
    }

    private static Map<String, Double> timers(Object o) {
        Map<String, Double> out = new LinkedHashMap<>();
        if (o instanceof Map<?, ?> m) {
            m.forEach((k, v) -> {
                if (v instanceof Number n) {
                    out.put(String.valueOf(k), n.doubleValue());
                }
            });
        }
        return out;
    }

    /** When a message of {@code type} was last seen (broker timestamp, ms), if since connecting. */
    public Optional<Long> lastSeen(String type) {
        return seen.ofType(type).stream().findFirst().map(m -> m.time().toEpochMilli());
    }

    /** The last messages seen since connecting (the inspector reads them). */
    public SeenMessages seen() {
        return seen;
    }

    /** Asks a dispatcher for a fresh snapshot (timers, queue): the view does before explaining a transition. */
    public void refresh(String dispatcher) {
        attach(dispatcher);
    }

    /** "Why isn't it firing?" in parts, or empty while the net has not arrived. */
    public Optional<WhyNotFiring> why(MonitoredInstance instance) {
        return net(instance.hash()).map(n -> new WhyNotFiring(n, instance, seen, System.currentTimeMillis()));
    }

    /**
     * "Why isn't it firing?" as text: blocking places, the trigger and when its type was last seen, a
     * timer's time left, each part of the guard with its value now, the last messages it waits for.
     */
    public String whyNotFiring(MonitoredInstance instance, String transitionId) {
        return why(instance).map(w -> w.explain(transitionId))
                .orElse("The net of " + instance.id() + " has not arrived yet.");
    }

    @Override
    public void close() {
        if (client != null) {
            client.close();
        }
    }
}
