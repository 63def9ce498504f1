package org.robograph.jipc.client;

import java.util.Optional;

/** Told of every connection state change, on the client's handler executor. */
@FunctionalInterface
public interface ConnectionStateListener {
    /** {@code cause} says why the connection was lost or refused, when known. */
    void stateChanged(ConnectionState state, Optional<Throwable> cause);
}
