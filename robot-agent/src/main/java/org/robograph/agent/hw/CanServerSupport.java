package org.robograph.agent.hw;

import java.util.Optional;
import java.util.concurrent.atomic.AtomicLong;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanBusException;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceProtocolException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** Decoding and sending with error counts, shared by the hardware servers. */
final class CanServerSupport {
    private static final Logger LOG = LoggerFactory.getLogger(CanServerSupport.class);

    private final String server;
    private final CanBus bus;
    private final AtomicLong badFrames = new AtomicLong();
    private final AtomicLong sendErrors = new AtomicLong();

    CanServerSupport(String server, CanBus bus) {
        this.server = server;
        this.bus = bus;
    }

    /** Lets only frames with identifier {@code id} through to this server's node. */
    static void filter(CanBus bus, int id) {
        try {
            bus.setFilters(java.util.List.of(org.robograph.agent.can.CanFilter.standard(id)));
        } catch (CanBusException e) {
            throw new IllegalStateException("cannot set CAN filters on " + bus.name() + ": " + e.getMessage(), e);
        }
    }

    Optional<DeviceMessage> decode(CanFrame frame) {
        try {
            return Optional.of(DeviceCodec.decode(frame));
        } catch (DeviceProtocolException e) {
            if (badFrames.incrementAndGet() <= 10) {
                LOG.warn("{}: bad frame {}: {}", server, frame, e.getMessage());
            }
            return Optional.empty();
        }
    }

    void send(DeviceMessage m) {
        try {
            bus.send(DeviceCodec.encode(m));
        } catch (CanBusException e) {
            if (sendErrors.incrementAndGet() <= 10) {
                LOG.warn("{}: cannot send {}: {}", server, m, e.getMessage());
            }
        }
    }

    long badFrames() {
        return badFrames.get();
    }
}
