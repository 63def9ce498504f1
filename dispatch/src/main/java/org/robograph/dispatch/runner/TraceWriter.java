package org.robograph.dispatch.runner;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.io.Writer;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.DispatcherListener;
import org.robograph.dispatch.StatusEvent;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.dispatch.engine.NetInstance;

/**
 * The runner's trace: one JSON object per line and happening, in order, each with {@code t} (virtual
 * seconds) and {@code kind}: {@code started}, {@code fired}, {@code published}, {@code ended},
 * {@code suspended}, {@code resumed}, {@code rejected}, {@code log}. See dispatch/README.md.
 */
public final class TraceWriter implements DispatcherListener {
    private static final Set<String> PROTOCOL = Set.of(Dispatcher.END, Dispatcher.ACCEPTED, Dispatcher.REJECTED,
            Dispatcher.STATUS);
    private final Writer out;
    private final Dispatcher dispatcher;

    public TraceWriter(Writer out, Dispatcher dispatcher) {
        this.out = out;
        this.dispatcher = dispatcher;
    }

    @Override
    public void onStatus(StatusEvent e, NetInstance instance) {
        Map<String, Object> line = line(e.time(), e.kind().wireName());
        line.put("id", e.id());
        switch (e.kind()) {
            case STARTED -> {
                line.put("net", e.net());
                line.put("marking", e.marking());
            }
            case FIRED -> {
                line.put("transition", e.transition().orElse(null));
                line.put("marking", e.marking());
            }
            case SUSPENDED, RESUMED -> line.put("marking", e.marking());
            case ENDED -> {
                line.put("status", e.status().orElse(null));
                line.put("result", e.result().orElse(null));
                line.put("error", e.error().orElse(null));
            }
            default -> {
                return;
            }
        }
        write(line);
    }

    @Override
    public void onPublished(BusMessage m, Optional<NetInstance> instance) {
        if (instance.isEmpty() || PROTOCOL.contains(m.type())) {
            return;
        }
        Map<String, Object> line = line(dispatcher.now(), "published");
        line.put("id", instance.get().id());
        line.put("type", m.type());
        line.put("to", m.to().orElse(null));
        line.put("data", m.data());
        write(line);
    }

    @Override
    public void onRejected(String id, String reason, BusMessage request) {
        Map<String, Object> line = line(dispatcher.now(), "rejected");
        line.put("id", id);
        line.put("request", request.type());
        line.put("from", request.from());
        line.put("reason", reason);
        write(line);
    }

    @Override
    public void onLog(NetInstance instance, String text) {
        Map<String, Object> line = line(dispatcher.now(), "log");
        line.put("id", instance.id());
        line.put("text", text);
        write(line);
    }

    private static Map<String, Object> line(double t, String kind) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("t", Json.seconds(t));
        m.put("kind", kind);
        return m;
    }

    private void write(Map<String, Object> line) {
        try {
            out.write(Json.write(line));
            out.write('\n');
            out.flush();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
