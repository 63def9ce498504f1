package org.robograph.agent.can;

import java.util.Objects;

/**
 * The value of {@code --can}: {@code loopback}, {@code socketcan:IFACE} or
 * {@code socketcand:HOST:PORT[/BUS]} (bus defaults to {@code can0}).
 */
public sealed interface CanBusSpec {

    /** An in-process loopback network. */
    record Loopback() implements CanBusSpec {
    }

    /** A Linux CAN interface through SocketCAN. */
    record SocketCan(String iface) implements CanBusSpec {
        public SocketCan {
            Objects.requireNonNull(iface, "iface");
        }
    }

    /** A bus over TCP through socketcand. */
    record Socketcand(String host, int port, String bus) implements CanBusSpec {
        public Socketcand {
            if (port < 1 || port > 65535) {
                throw new IllegalArgumentException("socketcand port " + port + " out of range 1..65535");
            }
        }
    }

    /** Parses a {@code --can} value; the message of the exception lists the accepted forms. */
    static CanBusSpec parse(String spec) {
        String usage = "expected --can loopback | socketcan:IFACE | socketcand:HOST:PORT[/BUS], got '" + spec + "'";
        if (spec == null || spec.isBlank()) {
            throw new IllegalArgumentException(usage);
        }
        if (spec.equals("loopback")) {
            return new Loopback();
        }
        if (spec.startsWith("socketcan:")) {
            String iface = spec.substring("socketcan:".length());
            if (iface.isEmpty() || iface.length() > 15 || iface.contains("/")) {
                throw new IllegalArgumentException(usage + " (interface names are 1-15 characters)");
            }
            return new SocketCan(iface);
        }
        if (spec.startsWith("socketcand:")) {
            String rest = spec.substring("socketcand:".length());
            String bus = "can0";
            int slash = rest.indexOf('/');
            if (slash >= 0) {
                bus = rest.substring(slash + 1);
                rest = rest.substring(0, slash);
            }
            int colon = rest.lastIndexOf(':');
            if (colon <= 0 || bus.isEmpty()) {
                throw new IllegalArgumentException(usage);
            }
            try {
                return new Socketcand(rest.substring(0, colon), Integer.parseInt(rest.substring(colon + 1)), bus);
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException(usage + " (port is not a number)");
            }
        }
        throw new IllegalArgumentException(usage);
    }
}
