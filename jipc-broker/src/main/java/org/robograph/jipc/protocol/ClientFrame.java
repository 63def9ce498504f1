package org.robograph.jipc.protocol;

import java.util.Objects;
import java.util.Optional;

/** Frames a client sends to the broker. */
public sealed interface ClientFrame extends Frame {

    /** {@code hello}: must be first. */
    record Hello(int version, String name, Optional<String> token) implements ClientFrame {
        public Hello {
            Objects.requireNonNull(name);
            Objects.requireNonNull(token);
        }

        @Override
        public String op() {
            return "hello";
        }
    }

    /** {@code define}: declares a message type; {@code schema} is kept as JSON and as its parsed form. */
    record Define(String type, Optional<RawJson> schemaJson, Optional<Schema> schema, boolean latest, String doc)
            implements ClientFrame {
        @Override
        public String op() {
            return "define";
        }
    }

    /** {@code sub}: subscribe to a type (pattern), optionally only from senders matching {@code from}. */
    record Sub(String sid, TypePattern type, Optional<NamePattern> from, boolean self) implements ClientFrame {
        @Override
        public String op() {
            return "sub";
        }
    }

    /** {@code unsub}. */
    record Unsub(String sid) implements ClientFrame {
        @Override
        public String op() {
            return "unsub";
        }
    }

    /** {@code pub}: publish {@code data} (a JSON object), optionally addressed and acknowledged. */
    record Pub(String type, RawJson data, Optional<NamePattern> to, Optional<Id> mid, boolean ack)
            implements ClientFrame {
        @Override
        public String op() {
            return "pub";
        }
    }

    /** {@code query}: a request expecting one {@code reply}. */
    record Query(String type, RawJson data, Optional<NamePattern> to, Id qid) implements ClientFrame {
        @Override
        public String op() {
            return "query";
        }
    }

    /** {@code reply}: the answer to a query, sent to the requester. */
    record Reply(Id qid, String to, RawJson data) implements ClientFrame {
        @Override
        public String op() {
            return "reply";
        }
    }

    /** {@code catalog}: asks for the message catalog. */
    record Catalog(Id qid) implements ClientFrame {
        @Override
        public String op() {
            return "catalog";
        }
    }

    /** {@code ping}: liveness; {@code t} is echoed in the {@code pong}. */
    record Ping(RawJson t) implements ClientFrame {
        @Override
        public String op() {
            return "ping";
        }
    }
}
