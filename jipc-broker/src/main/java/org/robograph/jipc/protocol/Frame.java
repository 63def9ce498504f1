package org.robograph.jipc.protocol;

/**
 * One JSON object on the wire. Closed: {@link ClientFrame} for client to broker, {@link ServerFrame} for
 * broker to client.
 */
public sealed interface Frame permits ClientFrame, ServerFrame {
    /** The {@code op} field. */
    String op();
}
