package org.robograph.jipc.broker.acl;

import java.util.Optional;

/** Decides whether a {@code hello} with this name and token is admitted. */
@FunctionalInterface
public interface Authenticator {
    /** The principal, or empty when the name or the token is refused. */
    Optional<Principal> authenticate(String name, Optional<String> token);
}
