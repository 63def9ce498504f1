package org.robograph.dispatch;

import java.util.Optional;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.nets.model.PetriNet;

/**
 * Observes a dispatcher on its own thread: the trace of the offline runner, the XML log and the journal
 * are listeners. Listeners must not call back into the dispatcher.
 */
public interface DispatcherListener {
    /** Every change of an instance, in order. */
    default void onStatus(StatusEvent event, NetInstance instance) {
    }

    /** A message the dispatcher sent; {@code instance} is the one whose action caused it, if any. */
    default void onPublished(BusMessage message, Optional<NetInstance> instance) {
    }

    /** A message the dispatcher acted on (a request, or an event delivered to at least one instance). */
    default void onReceived(BusMessage message) {
    }

    /** A run or cancel request refused. */
    default void onRejected(String id, String reason, BusMessage request) {
    }

    /** A {@code <log>} action. */
    default void onLog(NetInstance instance, String text) {
    }

    /** The loop finished a task and everything it caused: a consistent point (the journal writes here). */
    default void onSettled(Dispatcher dispatcher) {
    }

    /** A net used for the first time by this dispatcher (per content hash). */
    default void onNetLoaded(PetriNet net, String hash) {
    }
}
