package org.robograph.jipc.client;

/** A publish found the bounded outbox full (disconnected, or connected and blocked for too long). */
public final class OutboxFullException extends JipcException {
    public OutboxFullException(String message) {
        super("outbox_full", message, null);
    }
}
