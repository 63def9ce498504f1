package org.robograph.agent.app;

import java.util.Map;
import java.util.Optional;
import java.util.function.Consumer;
import java.util.function.Function;
import org.robograph.dispatch.bus.Bus;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.client.Publication;

/**
 * The dispatcher's {@link Bus} over a {@link JipcClient}. A stop-gap on the agent's side until the
 * dispatch module ships its own JIPC adapter ({@code org.robograph.dispatch.bus.JipcBus}).
 */
public final class JipcDispatchBus implements Bus {
    private final JipcClient client;

    public JipcDispatchBus(JipcClient client) {
        this.client = client;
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
        var s = client.subscribe(typePattern, fromPattern, m -> handler.accept(toBus(m)));
        return s::close;
    }

    @Override
    public Subscription serveQueries(String type, Function<BusMessage, Map<String, Object>> responder) {
        var s = client.onQuery(type, m -> responder.apply(toBus(m)));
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
