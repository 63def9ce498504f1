package org.robograph.dispatch.log;

import java.io.BufferedWriter;
import java.io.Closeable;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.time.Clock;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.DispatcherListener;
import org.robograph.dispatch.NetText;
import org.robograph.dispatch.StatusEvent;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.dispatch.runner.Json;
import org.robograph.nets.model.PetriNet;

/**
 * Writes {@code *.log.xml}: a header line, then one element per line, flushed per event: every status
 * event, every message sent or acted on, refusals, {@code <log>} lines, and the full XML of each net the
 * first time a file uses it. When the file passes {@code maxBytes} it is renamed {@code NAME.1.log.xml},
 * {@code NAME.2.log.xml}... and a new file starts (with the nets again as they are used).
 */
public final class LogWriter implements DispatcherListener, Closeable {
    public static final long DEFAULT_MAX_BYTES = 64L * 1024 * 1024;

    private final Path file;
    private final long maxBytes;
    private final String dispatcher;
    private final Clock wallClock;
    private final Map<String, PetriNet> netsByHash = new LinkedHashMap<>();
    private final Set<String> writtenInThisFile = new HashSet<>();
    private final Map<PetriNet, String> hashOf = new java.util.IdentityHashMap<>();
    private Writer out;
    private long bytes;
    private int part;

    public LogWriter(Path file, String dispatcher, long maxBytes, Clock wallClock) {
        this.file = file;
        this.dispatcher = dispatcher;
        this.maxBytes = maxBytes;
        this.wallClock = wallClock;
        try {
            Path parent = file.toAbsolutePath().getParent();
            if (parent != null) {
                Files.createDirectories(parent);
            }
            while (Files.exists(rotated(part + 1))) {
                part++;
            }
            open();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot open log " + file, e);
        }
    }

    public Path file() {
        return file;
    }

    /** The name of rotated part {@code n}: {@code r1.log.xml} becomes {@code r1.3.log.xml}. */
    public Path rotated(int n) {
        String name = file.getFileName().toString();
        String base = name.endsWith(".log.xml") ? name.substring(0, name.length() - ".log.xml".length()) : name;
        return file.resolveSibling(base + "." + n + ".log.xml");
    }

    private void open() throws IOException {
        boolean fresh = !Files.exists(file) || Files.size(file) == 0;
        out = new BufferedWriter(Files.newBufferedWriter(file, StandardCharsets.UTF_8, StandardOpenOption.CREATE,
                StandardOpenOption.APPEND));
        bytes = Files.exists(file) ? Files.size(file) : 0;
        writtenInThisFile.clear();
        if (fresh) {
            raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?><" + LogFormat.ROOT + " xmlns=\"" + LogFormat.NAMESPACE
                    + "\" version=\"1\" dispatcher=\"" + LogFormat.escape(dispatcher) + "\" opened=\""
                    + wallClock.instant() + "\" part=\"" + (part + 1) + "\">");
        } else {
            // appending after a restart: a line that a crash cut short must not swallow the next one
            raw("");
            line("reopened", attrs("wall", wallClock.instant().toString()), null);
        }
    }

    @Override
    public synchronized void onStatus(StatusEvent e, NetInstance instance) {
        maybeRotate();
        Map<String, String> a = attrs("seq", Long.toString(e.seq()), "time", Json.seconds(e.time()).toPlainString(),
                "kind", e.kind().wireName(), "id", e.id(), "net", e.net());
        e.transition().ifPresent(t -> a.put("transition", t));
        a.put("marking", Json.write(e.marking()));
        if (!e.vars().isEmpty()) {
            a.put("vars", Json.write(e.vars()));
        }
        e.status().ifPresent(s -> {
            a.put("status", s);
            a.put("result", Json.write(e.result().orElse(null)));
            e.error().ifPresent(err -> a.put("error", err));
        });
        if (e.position() > 0) {
            a.put("position", Integer.toString(e.position()));
        }
        ensureNet(instance.net());
        line("status", a, null);
    }

    @Override
    public synchronized void onPublished(BusMessage m, Optional<NetInstance> instance) {
        maybeRotate();
        Map<String, String> a = attrs("type", m.type());
        m.to().ifPresent(t -> a.put("to", t));
        instance.ifPresent(i -> a.put("id", i.id()));
        a.put("data", Json.write(m.data()));
        line("sent", a, null);
    }

    @Override
    public synchronized void onReceived(BusMessage m) {
        maybeRotate();
        Map<String, String> a = attrs("type", m.type(), "from", m.from());
        m.to().ifPresent(t -> a.put("to", t));
        a.put("data", Json.write(m.data()));
        line("received", a, null);
    }

    @Override
    public synchronized void onRejected(String id, String reason, BusMessage request) {
        maybeRotate();
        line("rejected", attrs("id", id, "request", request.type(), "from", request.from(), "reason", reason), null);
    }

    @Override
    public synchronized void onLog(NetInstance instance, String text) {
        maybeRotate();
        line("log", attrs("id", instance.id(), "net", instance.net().name()), text);
    }

    @Override
    public synchronized void onNetLoaded(PetriNet net, String hash) {
        maybeRotate();
        netsByHash.put(hash, net);
        ensureNet(net);
    }

    private void ensureNet(PetriNet net) {
        String hash = hashOf.computeIfAbsent(net, Dispatcher::contentHash);
        if (writtenInThisFile.add(hash)) {
            netsByHash.putIfAbsent(hash, net);
            line("net", attrs("name", net.name(), "hash", hash), NetText.of(net));
        }
    }

    private static Map<String, String> attrs(String... kv) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i + 1 < kv.length; i += 2) {
            m.put(kv[i], kv[i + 1]);
        }
        return m;
    }

    private void line(String element, Map<String, String> attributes, String text) {
        StringBuilder b = new StringBuilder(128).append('<').append(element);
        b.append(" wall=\"").append(attributes.containsKey("wall") ? attributes.remove("wall") : wallClock.instant().toString()).append('"');
        attributes.forEach((k, v) -> b.append(' ').append(k).append("=\"").append(LogFormat.escape(v)).append('"'));
        if (text == null) {
            b.append("/>");
        } else {
            b.append('>').append(LogFormat.escape(text)).append("</").append(element).append('>');
        }
        raw(b.toString());
    }

    /** Rotation happens between events, so a net's XML and the event that needed it share a file. */
    private void maybeRotate() {
        if (bytes >= maxBytes) {
            rotate();
        }
    }

    private void raw(String s) {
        try {
            out.write(s);
            out.write('\n');
            out.flush();
            bytes += s.getBytes(StandardCharsets.UTF_8).length + 1;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write log " + file, e);
        }
    }

    private void rotate() {
        try {
            out.close();
            part++;
            Files.move(file, rotated(part), StandardCopyOption.ATOMIC_MOVE);
            open();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot rotate log " + file, e);
        }
    }

    @Override
    public synchronized void close() {
        try {
            out.close();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
