package org.robograph.dispatch.bus;

import java.util.Map;
import java.util.Optional;
import java.util.function.Consumer;
import java.util.function.Function;

/**
 * What a dispatcher needs from a message bus. Handlers may be called on any thread; the dispatcher hands
 * them to its own loop. A bus never delivers a client's own publications back to it.
 */
public interface Bus extends AutoCloseable {

    /** The name this client is known by (the sender stamped on its publications). */
    String name();

    /** Publishes {@code data} as {@code type}, addressed to {@code to} when present. */
    void publish(String type, Map<String, Object> data, Optional<String> to);

    /** Subscribes to {@code typePattern} from senders matching {@code fromPattern}. */
    Subscription subscribe(String typePattern, String fromPattern, Consumer<BusMessage> handler);

    /** Answers queries of {@code type} addressed to this client with what {@code responder} returns. */
    Subscription serveQueries(String type, Function<BusMessage, Map<String, Object>> responder);

    @Override
    default void close() {
    }

    /** A live subscription; closing it stops delivery. */
    interface Subscription extends AutoCloseable {
        @Override
        void close();
    }
}
