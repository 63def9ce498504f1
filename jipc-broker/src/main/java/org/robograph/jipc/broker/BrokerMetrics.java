package org.robograph.jipc.broker;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.LongAdder;

/** The broker's counters. A snapshot is served by the {@code $SYS/metrics} query and the CLI. */
public final class BrokerMetrics {
    final AtomicInteger connections = new AtomicInteger();
    final AtomicInteger clients = new AtomicInteger();
    final LongAdder connectionsTotal = new LongAdder();
    final LongAdder msgsIn = new LongAdder();
    final LongAdder msgsOut = new LongAdder();
    final LongAdder drops = new LongAdder();
    final LongAdder duplicates = new LongAdder();
    final LongAdder refusals = new LongAdder();
    final LongAdder unauthorized = new LongAdder();
    final LongAdder protocolErrors = new LongAdder();
    final LongAdder slowConsumers = new LongAdder();
    final LongAdder noReceiver = new LongAdder();
    private final long started = System.currentTimeMillis();

    /** Open TCP connections, including those that have not said hello. */
    public int connections() {
        return connections.get();
    }

    /** Clients that said hello and are connected. */
    public int clients() {
        return clients.get();
    }

    public long refusals() {
        return refusals.sum();
    }

    public long slowConsumers() {
        return slowConsumers.sum();
    }

    public long drops() {
        return drops.sum();
    }

    public long protocolErrors() {
        return protocolErrors.sum();
    }

    /** All counters by name, in a stable order. */
    public Map<String, Object> snapshot() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("connections", connections.get());
        m.put("clients", clients.get());
        m.put("connectionsTotal", connectionsTotal.sum());
        m.put("msgsIn", msgsIn.sum());
        m.put("msgsOut", msgsOut.sum());
        m.put("drops", drops.sum());
        m.put("duplicates", duplicates.sum());
        m.put("refusals", refusals.sum());
        m.put("unauthorized", unauthorized.sum());
        m.put("protocolErrors", protocolErrors.sum());
        m.put("slowConsumers", slowConsumers.sum());
        m.put("noReceiver", noReceiver.sum());
        m.put("uptimeMs", System.currentTimeMillis() - started);
        return m;
    }
}
