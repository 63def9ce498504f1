package org.robograph.jipc.client;

/** An active subscription; {@link #close()} unsubscribes. It is renewed automatically after reconnection. */
public interface Subscription extends AutoCloseable {
    /** The subscription id on the wire. */
    String sid();

    @Override
    void close();
}
