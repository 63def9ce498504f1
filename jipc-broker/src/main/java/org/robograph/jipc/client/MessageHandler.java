package org.robograph.jipc.client;

/** Receives the messages of one subscription, on the client's handler executor, in arrival order. */
@FunctionalInterface
public interface MessageHandler {
    void onMessage(Message message) throws Exception;
}
