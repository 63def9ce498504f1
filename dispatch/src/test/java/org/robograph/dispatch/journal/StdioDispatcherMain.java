package org.robograph.dispatch.journal;

import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.dispatch.RealTimeDispatcher;
import org.robograph.dispatch.bus.Bus;
import org.robograph.dispatch.bus.InMemoryBus;
import org.robograph.dispatch.runner.Json;

/**
 * A real-time dispatcher {@code r1/dispatch} with a journal, for the kill -9 test: messages come in as
 * JSON lines on stdin ({@code type, from, to, data}) and everything published goes out on stdout.
 */
public final class StdioDispatcherMain {
    private StdioDispatcherMain() {
    }

    public static void main(String[] args) throws Exception {
        Path journalDir = Path.of(args[0]);
        PrintStream out = new PrintStream(System.out, true, StandardCharsets.UTF_8);
        InMemoryBus bus = new InMemoryBus();
        Bus probe = bus.client("r1/test");
        probe.subscribe("*", "*", m -> {
            Map<String, Object> line = new LinkedHashMap<>();
            line.put("type", m.type());
            line.put("from", m.from());
            line.put("to", m.to().orElse(null));
            line.put("data", m.data());
            synchronized (out) {
                out.println(Json.write(line));
            }
        });
        RealTimeDispatcher rt = RealTimeDispatcher.start(Dispatcher.Config.named("r1/dispatch").withPublishStatus(false),
                bus.client("r1/dispatch"), LibraryNetSource.of(java.util.List.of()), Optional.empty(), 0,
                Optional.of(journalDir));
        int restored = rt.restored();
        synchronized (out) {
            out.println(Json.write(Map.of("type", "ready", "restored", restored)));
        }
        BufferedReader in = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
        String l;
        while ((l = in.readLine()) != null) {
            if (l.isBlank()) {
                continue;
            }
            Map<String, Object> m = Json.readMap(l);
            @SuppressWarnings("unchecked")
            Map<String, Object> data = (Map<String, Object>) m.getOrDefault("data", Map.of());
            bus.client((String) m.getOrDefault("from", "r1/test")).publish((String) m.get("type"), data,
                    Optional.ofNullable((String) m.get("to")));
        }
    }
}
