package org.robograph.jipc.client;

/** Where a client's connection stands. */
public enum ConnectionState {
    /** Opening a connection or waiting for {@code welcome}. */
    CONNECTING,
    /** Welcomed; subscriptions and definitions are in place. */
    CONNECTED,
    /** Lost; a reconnection is scheduled with back-off. */
    DISCONNECTED,
    /** Closed by {@link JipcClient#close()} or refused for good (unauthorized, name in use at first connect). */
    CLOSED
}
