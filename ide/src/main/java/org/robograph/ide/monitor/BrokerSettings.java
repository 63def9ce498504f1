package org.robograph.ide.monitor;

import java.util.Optional;

/** How the monitor connects: {@code host:port}, the client name, and the token (empty: none). */
public record BrokerSettings(String address, String name, String token) {
    public static final BrokerSettings DEFAULTS = new BrokerSettings("127.0.0.1:1381", "ide/monitor", "");

    public BrokerSettings {
        address = address == null ? "" : address.strip();
        name = name == null ? "" : name.strip();
        token = token == null ? "" : token;
    }

    public Optional<String> tokenIfAny() {
        return token.isEmpty() ? Optional.empty() : Optional.of(token);
    }

    public BrokerSettings withAddress(String a) {
        return new BrokerSettings(a, name, token);
    }
}
