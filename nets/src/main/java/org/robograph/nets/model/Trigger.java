package org.robograph.nets.model;

import java.util.Objects;
import java.util.Optional;

/** What a transition waits for. A transition without a trigger is immediate. */
public sealed interface Trigger {

    /** The arrival of a message of {@code type}; {@code from} replaces the dispatcher's sender scope. */
    record OnMessage(String type, Optional<String> from) implements Trigger {
        public OnMessage {
            Objects.requireNonNull(type, "type");
            Objects.requireNonNull(from, "from");
        }

        public static OnMessage of(String type) {
            return new OnMessage(type, Optional.empty());
        }
    }

    /** The expiry of the instance's timer {@code name}. */
    record OnTimer(String name) implements Trigger {
        public OnTimer {
            Objects.requireNonNull(name, "name");
        }
    }
}
