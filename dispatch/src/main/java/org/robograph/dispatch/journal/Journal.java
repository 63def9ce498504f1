package org.robograph.dispatch.journal;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.time.Instant;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.DispatcherListener;
import org.robograph.dispatch.NetText;
import org.robograph.dispatch.Snapshot;
import org.robograph.dispatch.StatusEvent;
import org.robograph.dispatch.engine.InstanceState;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.dispatch.engine.TaskInfo;
import org.robograph.dispatch.runner.Json;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.xml.NetReader;

/**
 * The recovery journal: {@code DIR/journal.json} holds every instance (net XML by content hash, marking,
 * variables, parameters, timers' remaining time, owner, priority, parent) and the serial queue. It is
 * rewritten (write, fsync, atomic rename) whenever the loop reaches a consistent point after a change,
 * so a dispatcher killed with {@code kill -9} finds the state of its last completed step. On restart
 * {@link #restoreInto} puts the instances back: running ones re-run the entry actions of their marked
 * places and continue; timers resume with the remaining time recorded at the last write
 * ({@link #refreshTimers} keeps it fresh while timers run).
 */
public final class Journal implements DispatcherListener {
    public static final String FILE = "journal.json";
    private final Path dir;
    private boolean dirty;

    public Journal(Path dir) {
        this.dir = dir;
        try {
            Files.createDirectories(dir);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot create journal folder " + dir, e);
        }
    }

    public Path file() {
        return dir.resolve(FILE);
    }

    @Override
    public void onStatus(StatusEvent event, NetInstance instance) {
        dirty = true;
    }

    /**
     * Marks the journal for rewriting when some instance has a running timer, so that the remaining times
     * on disk stay fresh; call it periodically on the dispatcher's loop ({@code dispatcher.execute}).
     */
    public void refreshTimers(Dispatcher dispatcher) {
        for (NetInstance i : dispatcher.instances()) {
            if (i.state() == InstanceState.RUNNING && !i.timerRemainingAll().isEmpty()) {
                dirty = true;
                return;
            }
        }
    }

    @Override
    public void onSettled(Dispatcher dispatcher) {
        if (dirty) {
            dirty = false;
            write(dispatcher.snapshotNow(), dispatcher);
        }
    }

    private void write(Snapshot s, Dispatcher dispatcher) {
        Map<String, Object> root = new LinkedHashMap<>();
        root.put("version", 1);
        root.put("dispatcher", s.dispatcher());
        root.put("seq", s.seq());
        root.put("written", Instant.now().toString());
        Map<String, String> nets = new LinkedHashMap<>();
        List<Map<String, Object>> instances = new ArrayList<>();
        for (Snapshot.InstanceView v : s.instances()) {
            NetInstance i = dispatcher.instance(v.id()).orElseThrow();
            nets.computeIfAbsent(v.netHash(), h -> NetText.of(i.net()));
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("id", v.id());
            m.put("net", v.netHash());
            m.put("state", v.state().name().toLowerCase(Locale.ROOT));
            m.put("owner", v.task().owner());
            m.put("requester", v.task().requester());
            m.put("priority", v.task().priority());
            m.put("mode", v.task().mode().xmlName());
            m.put("parent", v.task().parent().orElse(null));
            m.put("params", v.params());
            m.put("vars", v.vars());
            m.put("marking", v.marking());
            m.put("timers", v.timers());
            instances.add(m);
        }
        root.put("nets", nets);
        root.put("instances", instances);
        root.put("suspended", s.suspended());
        root.put("queued", s.queued());
        byte[] bytes = Json.write(root).getBytes(StandardCharsets.UTF_8);
        Path tmp = dir.resolve(FILE + ".tmp");
        try (FileChannel ch = FileChannel.open(tmp, StandardOpenOption.CREATE, StandardOpenOption.WRITE,
                StandardOpenOption.TRUNCATE_EXISTING)) {
            ch.write(ByteBuffer.wrap(bytes));
            ch.force(true);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write journal " + tmp, e);
        }
        try {
            try {
                Files.move(tmp, file(), StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, file(), StandardCopyOption.REPLACE_EXISTING);
            }
        } catch (IOException e) {
            throw new UncheckedIOException("cannot replace journal " + file(), e);
        }
    }

    /**
     * Reads the journal, if any, and puts its instances back into {@code dispatcher} on its loop. Returns
     * how many instances came back. Call before the dispatcher takes requests.
     */
    public int restoreInto(Dispatcher dispatcher) {
        Path f = file();
        if (!Files.exists(f)) {
            return 0;
        }
        Map<String, Object> root;
        try {
            root = Json.readMap(Files.readString(f, StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read journal " + f, e);
        }
        @SuppressWarnings("unchecked")
        Map<String, String> netXml = (Map<String, String>) root.getOrDefault("nets", Map.of());
        Map<String, PetriNet> nets = new LinkedHashMap<>();
        netXml.forEach((hash, xml) -> nets.put(hash, NetReader.read(xml, f + " net " + hash)));
        List<Dispatcher.Restored> restored = new ArrayList<>();
        @SuppressWarnings("unchecked")
        List<Map<String, Object>> instances = (List<Map<String, Object>>) root.getOrDefault("instances", List.of());
        for (Map<String, Object> m : instances) {
            restored.add(restored(m, nets));
        }
        long seq = ((Number) root.getOrDefault("seq", 0)).longValue();
        @SuppressWarnings("unchecked")
        List<String> suspended = (List<String>) root.getOrDefault("suspended", List.of());
        @SuppressWarnings("unchecked")
        List<String> queued = (List<String>) root.getOrDefault("queued", List.of());
        java.util.concurrent.CompletableFuture<Void> done = new java.util.concurrent.CompletableFuture<>();
        dispatcher.execute(() -> {
            try {
                dispatcher.restore(restored, seq, suspended, queued);
                done.complete(null);
            } catch (RuntimeException e) {
                done.completeExceptionally(e);
            }
        });
        try {
            done.get(30, java.util.concurrent.TimeUnit.SECONDS);
        } catch (java.util.concurrent.ExecutionException e) {
            throw new IllegalStateException("cannot restore journal " + f + ": " + e.getCause().getMessage(), e.getCause());
        } catch (Exception e) {
            throw new IllegalStateException("cannot restore journal " + f + ": " + e, e);
        }
        return restored.size();
    }

    @SuppressWarnings("unchecked")
    private static Dispatcher.Restored restored(Map<String, Object> m, Map<String, PetriNet> nets) {
        String id = (String) m.get("id");
        PetriNet net = nets.get((String) m.get("net"));
        if (net == null) {
            throw new IllegalStateException("journal: instance '" + id + "' refers to unknown net " + m.get("net"));
        }
        FiringRule rule = FiringRule.of(net);
        long[] marking = new long[rule.words()];
        for (String place : (List<String>) m.getOrDefault("marking", List.of())) {
            int p = rule.placeIndex(place).orElseThrow(() -> new IllegalStateException(
                    "journal: instance '" + id + "' marks unknown place '" + place + "'"));
            marking[p >>> 6] |= 1L << p;
        }
        TaskInfo task = new TaskInfo((String) m.get("owner"), (String) m.get("requester"),
                ((Number) m.getOrDefault("priority", 0)).intValue(),
                RunMode.fromXmlName((String) m.getOrDefault("mode", "parallel")).orElse(RunMode.PARALLEL),
                Optional.ofNullable((String) m.get("parent")));
        Map<String, Double> timers = new LinkedHashMap<>();
        ((Map<String, Object>) m.getOrDefault("timers", Map.of())).forEach((k, v) -> timers.put(k, ((Number) v).doubleValue()));
        InstanceState state = InstanceState.valueOf(((String) m.get("state")).toUpperCase(Locale.ROOT));
        return new Dispatcher.Restored(id, net, task, state, (Map<String, Object>) m.getOrDefault("params", Map.of()),
                (Map<String, Object>) m.getOrDefault("vars", Map.of()), marking, timers);
    }
}
