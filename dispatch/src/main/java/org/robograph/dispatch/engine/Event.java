package org.robograph.dispatch.engine;

import java.util.Objects;
import org.robograph.dispatch.bus.BusMessage;

/** One happening an instance handles in one step. */
public sealed interface Event {

    /** A message; {@code inScope} says whether its sender is in the dispatcher's scope or it was addressed to it. */
    record Message(BusMessage message, boolean inScope) implements Event {
        public Message {
            Objects.requireNonNull(message, "message");
        }
    }

    /** The expiry of the instance's timer {@code name}. */
    record TimerExpired(String name) implements Event {
        public TimerExpired {
            Objects.requireNonNull(name, "name");
        }
    }
}
