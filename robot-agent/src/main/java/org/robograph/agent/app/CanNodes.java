package org.robograph.agent.app;

import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanBusException;
import org.robograph.agent.can.CanBusSpec;
import org.robograph.agent.can.LoopbackCanBus;
import org.robograph.agent.can.SocketCanBus;
import org.robograph.agent.can.socketcand.SocketcandCanBus;

/** Opens one connection to the robot's CAN bus per hardware server. */
@FunctionalInterface
public interface CanNodes {

    CanBus open(String node) throws CanBusException;

    /** Nodes on an in-process loopback network (shared with simulated devices). */
    static CanNodes loopback(LoopbackCanBus.Network network) {
        return network::openNode;
    }

    /** The nodes for a {@code --can} value; {@code loopback} gets a fresh network of its own. */
    static CanNodes of(CanBusSpec spec) {
        if (spec instanceof CanBusSpec.SocketCan s) {
            return node -> SocketCanBus.open(s.iface());
        }
        if (spec instanceof CanBusSpec.Socketcand s) {
            return node -> SocketcandCanBus.connect(s.host(), s.port(), s.bus());
        }
        return loopback(LoopbackCanBus.network());
    }
}
