package org.robograph.jipc.protocol;

import java.util.List;
import java.util.Optional;

/** Frames the broker sends to a client. */
public sealed interface ServerFrame extends Frame {

    /**
     * {@code welcome}: answers {@code hello}. {@code idleTimeoutMs}, {@code user} and {@code roles} are
     * extensions (JIPC.md allows compatible additions): a client that sends nothing for
     * {@code idleTimeoutMs} is closed, so it should ping; {@code user} is the ACL entry that admitted the
     * client ({@code (open)} without an ACL) and {@code roles} its role names.
     */
    record Welcome(int version, String name, String session, String server, int maxFrame, long idleTimeoutMs,
                   String user, List<String> roles) implements ServerFrame {
        public Welcome {
            roles = List.copyOf(roles);
        }

        /** A welcome without user and roles (as parsed from a broker that does not send them). */
        public Welcome(int version, String name, String session, String server, int maxFrame, long idleTimeoutMs) {
            this(version, name, session, server, maxFrame, idleTimeoutMs, "", List.of());
        }

        @Override
        public String op() {
            return "welcome";
        }
    }

    /** {@code msg}: a delivered publish or query. */
    record Msg(String type, String from, Optional<String> to, long ts, long seq, RawJson data,
               Optional<Id> mid, Optional<Id> qid) implements ServerFrame {
        @Override
        public String op() {
            return "msg";
        }
    }

    /** {@code reply}: the answer to one of this client's queries. */
    record Reply(Id qid, String from, RawJson data) implements ServerFrame {
        @Override
        public String op() {
            return "reply";
        }
    }

    /** {@code ack}: an acknowledged publish reached {@code delivered} receivers. */
    record Ack(Id mid, int delivered) implements ServerFrame {
        @Override
        public String op() {
            return "ack";
        }
    }

    /** {@code catalog}: the message catalog. */
    record Catalog(Id qid, List<CatalogEntry> types) implements ServerFrame {
        public Catalog {
            types = List.copyOf(types);
        }

        @Override
        public String op() {
            return "catalog";
        }
    }

    /** {@code error}: {@code ref} names the mid, qid, sid or op it answers. */
    record Error(String code, String message, Optional<String> ref) implements ServerFrame {
        @Override
        public String op() {
            return "error";
        }
    }

    /** {@code pong}: answers {@code ping} with the same {@code t}. */
    record Pong(RawJson t) implements ServerFrame {
        @Override
        public String op() {
            return "pong";
        }
    }

    /** One type of the catalog. */
    record CatalogEntry(String type, Optional<RawJson> schema, boolean latest, String doc,
                        List<String> publishers, List<String> subscribers) {
        public CatalogEntry {
            publishers = List.copyOf(publishers);
            subscribers = List.copyOf(subscribers);
        }
    }
}
