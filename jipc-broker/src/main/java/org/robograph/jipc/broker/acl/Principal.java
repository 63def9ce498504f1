package org.robograph.jipc.broker.acl;

import io.netty.util.AttributeKey;

/** An authenticated client: the name it connected as, the ACL user entry that admitted it, its permissions. */
public record Principal(String name, String user, Permissions permissions) {
    /** Where the pipeline keeps the principal of a connection once {@code hello} succeeded. */
    public static final AttributeKey<Principal> KEY = AttributeKey.valueOf("jipc.principal");

    /** A client of the open broker (no ACL file). */
    public static Principal open(String name) {
        return new Principal(name, "(open)", Permissions.ALL);
    }
}
