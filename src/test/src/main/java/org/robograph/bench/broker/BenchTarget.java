package org.robograph.bench.broker;

import java.util.function.Consumer;

/** One broker under test: started and stopped by the bench, spoken to through {@link Conn}. */
interface BenchTarget extends AutoCloseable {
    String name();

    /** Starts the broker on a free loopback port. */
    void start() throws Exception;

    /** A client connection named {@code id}. */
    Conn connect(String id) throws Exception;

    @Override
    void close() throws Exception;

    /** The same three operations on every target: subscribe, publish, close. */
    interface Conn extends AutoCloseable {
        /** Payloads of {@code subject} reach {@code handler} (on the client library's thread). */
        void subscribe(String subject, Consumer<byte[]> handler) throws Exception;

        /** Fire-and-forget (QoS 0) publish of an opaque payload (here: a JSON object). */
        void publish(String subject, byte[] payload) throws Exception;

        /** Waits until the subscription is active at the broker (round trip). */
        void sync() throws Exception;

        @Override
        void close() throws Exception;
    }
}
