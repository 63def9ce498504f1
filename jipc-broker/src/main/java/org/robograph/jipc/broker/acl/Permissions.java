package org.robograph.jipc.broker.acl;

import org.robograph.jipc.protocol.NamePattern;
import org.robograph.jipc.protocol.TypePattern;

import java.util.List;
import java.util.Optional;

/** What one connected client may do. Evaluated for every op it sends and every message it would receive. */
public interface Permissions {
    /** Everything allowed: the open broker without an ACL file. */
    Permissions ALL = new Permissions() {
        @Override
        public boolean mayPublish(String type, Optional<NamePattern> to) {
            return true;
        }

        @Override
        public boolean mayQuery(String type, Optional<NamePattern> to) {
            return true;
        }

        @Override
        public boolean maySubscribe(TypePattern type) {
            return true;
        }

        @Override
        public boolean mayReceive(String type, String from, boolean addressedToReceiver) {
            return true;
        }

        @Override
        public boolean mayDefine(String type) {
            return true;
        }

        @Override
        public boolean isUnrestricted() {
            return true;
        }
    };

    boolean mayPublish(String type, Optional<NamePattern> to);

    boolean mayQuery(String type, Optional<NamePattern> to);

    /** True when some rule could let a message of a type matching {@code type} through. */
    boolean maySubscribe(TypePattern type);

    /** True when a message of {@code type} from {@code from} may be delivered to this client. */
    boolean mayReceive(String type, String from, boolean addressedToReceiver);

    boolean mayDefine(String type);

    /** Names of the roles these permissions were granted by (empty for the open broker). */
    default List<String> roles() {
        return List.of();
    }

    /** True when every check passes, so the router can skip them. */
    default boolean isUnrestricted() {
        return false;
    }
}
