package org.robograph.dispatch.bus;

import java.util.Map;
import java.util.Optional;
import java.util.function.Consumer;
import java.util.function.Function;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.client.Publication;

/** The {@link Bus} over a JIPC broker: a thin adapter on {@link JipcClient} (client side only). */
public final class JipcBus implements Bus {
    private final JipcClient client;

    public JipcBus(JipcClient client) {
        this.client = client;
    }

    public JipcClient client() {
        return client;
    }

    @Override
    public String name() {
        return client.name();
    }

    @Override
    public void publish(String type, Map<String, Object> data, Optional<String> to) {
        client.publish(new Publication(type, data, to));
    }

    @Override
    public Subscription subscribe(String typePattern, String fromPattern, Consumer<BusMessage> handler) {
        org.robograph.jipc.client.Subscription s = client.subscribe(typePattern,
                fromPattern.equals("*") ? null : fromPattern, m -> handler.accept(toBus(m)));
        return s::close;
    }

    @Override
    public Subscription serveQueries(String type, Function<BusMessage, Map<String, Object>> responder) {
        org.robograph.jipc.client.Subscription s = client.onQuery(type, m -> responder.apply(toBus(m)));
        return s::close;
    }

    private static BusMessage toBus(Message m) {
        return new BusMessage(m.type(), m.from(), m.to(), m.data());
    }

    @Override
    public void close() {
        client.close();
    }
}
