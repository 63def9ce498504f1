package org.robograph.dispatch.bus;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.Consumer;
import java.util.function.Function;

/**
 * A bus inside one JVM with JIPC's delivery rules (type and sender patterns, addressing, no echo to the
 * publisher). Delivery is synchronous on the publishing thread, in subscription order, which keeps
 * offline runs deterministic. Each participant gets its own {@link Bus} view with {@link #client(String)}.
 */
public final class InMemoryBus {
    private final List<Sub> subs = new CopyOnWriteArrayList<>();
    private final List<QueryServer> servers = new CopyOnWriteArrayList<>();

    public Bus client(String name) {
        return new Client(name);
    }

    /** Sends a query to the server of {@code type} named {@code to}; the answer, or empty when none serves it. */
    public Optional<Map<String, Object>> query(String from, String type, Map<String, Object> data, String to) {
        for (QueryServer s : servers) {
            if (s.type.equals(type) && NamePattern.matches(to, s.owner)) {
                return Optional.of(s.responder.apply(BusMessage.to(type, from, to, data)));
            }
        }
        return Optional.empty();
    }

    /** Like {@link #query} but completes asynchronously, for callers that must not block a loop. */
    public CompletableFuture<Optional<Map<String, Object>>> queryAsync(String from, String type, Map<String, Object> data, String to) {
        return CompletableFuture.supplyAsync(() -> query(from, type, data, to));
    }

    private void deliver(BusMessage m) {
        List<Sub> matching = new ArrayList<>(2);
        for (Sub s : subs) {
            if (!s.owner.equals(m.from()) && NamePattern.typeMatches(s.typePattern, m.type())
                    && NamePattern.matches(s.fromPattern, m.from())
                    && m.to().map(to -> NamePattern.matches(to, s.owner)).orElse(true)) {
                matching.add(s);
            }
        }
        for (Sub s : matching) {
            s.handler.accept(m);
        }
    }

    private final class Client implements Bus {
        private final String name;

        Client(String name) {
            this.name = name;
        }

        @Override
        public String name() {
            return name;
        }

        @Override
        public void publish(String type, Map<String, Object> data, Optional<String> to) {
            deliver(new BusMessage(type, name, to, data));
        }

        @Override
        public Subscription subscribe(String typePattern, String fromPattern, Consumer<BusMessage> handler) {
            Sub s = new Sub(name, typePattern, fromPattern, handler);
            subs.add(s);
            return () -> subs.remove(s);
        }

        @Override
        public Subscription serveQueries(String type, Function<BusMessage, Map<String, Object>> responder) {
            QueryServer s = new QueryServer(name, type, responder);
            servers.add(s);
            return () -> servers.remove(s);
        }

        @Override
        public void close() {
            subs.removeIf(s -> s.owner.equals(name));
            servers.removeIf(s -> s.owner.equals(name));
        }
    }

    private record Sub(String owner, String typePattern, String fromPattern, Consumer<BusMessage> handler) {
    }

    private record QueryServer(String owner, String type, Function<BusMessage, Map<String, Object>> responder) {
    }
}
