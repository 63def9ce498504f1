package org.robograph.agent.can;

import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.function.Consumer;

/**
 * One node's connection to a CAN bus. A node never receives its own frames. Frames pass the
 * node's filters (by default everything) before they reach the listeners and the receive queue.
 *
 * <p>Received frames go to every registered listener (on the bus's receive thread) and, if no
 * listener is registered, to a bounded queue read by {@link #receive(Duration)}.
 */
public interface CanBus extends AutoCloseable {

    /** A name for logs: the node or interface name. */
    String name();

    /** Puts a frame on the bus. */
    void send(CanFrame frame) throws CanBusException;

    /** Registers a listener; closing the returned handle removes it. */
    Registration onReceive(Consumer<CanFrame> listener);

    /** The next received frame, waiting at most {@code timeout}; empty on timeout or when closed. */
    Optional<CanFrame> receive(Duration timeout) throws CanBusException;

    /** Replaces the acceptance filters; a frame passes if any filter matches; empty rejects all. */
    void setFilters(List<CanFilter> filters) throws CanBusException;

    /** Closes the node without waiting for traffic; pending receives return empty. */
    @Override
    void close();

    /** Handle of a listener registration. */
    interface Registration extends AutoCloseable {
        @Override
        void close();
    }
}
