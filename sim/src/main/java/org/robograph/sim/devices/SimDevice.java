package org.robograph.sim.devices;

import java.util.Objects;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanBusException;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;

/**
 * One simulated node on the robot's CAN bus. It moves only in {@link #step(double)}, called by the
 * simulation after each world step with the simulated time, and sends its heartbeat every 250 ms of
 * simulated time. Fault injection: {@link #setSilent(boolean)} makes the node send nothing at all
 * (a dead node), so its heartbeat stops too.
 */
public abstract class SimDevice {
    /** Heartbeat period of every node (docs/device-protocol.md). */
    public static final double HEARTBEAT_PERIOD = 0.25;

    private final DeviceNode node;
    private final CanBus bus;
    private final double bootTime;
    private double nextHeartbeat;
    private volatile boolean silent;
    private long framesSent;
    private long sendErrors;

    protected SimDevice(DeviceNode node, CanBus bus, double now) {
        this.node = Objects.requireNonNull(node, "node");
        this.bus = Objects.requireNonNull(bus, "bus");
        this.bootTime = now;
        this.nextHeartbeat = now;
    }

    public DeviceNode node() {
        return node;
    }

    public CanBus bus() {
        return bus;
    }

    /** Fault injection: a silent node sends no frame (status or heartbeat) and ignores commands. */
    public void setSilent(boolean silent) {
        this.silent = silent;
    }

    public boolean isSilent() {
        return silent;
    }

    public long framesSent() {
        return framesSent;
    }

    /** Frames the bus refused (closed, queue full); counted, never thrown into the simulation loop. */
    public long sendErrors() {
        return sendErrors;
    }

    /** Advances the node to simulated time {@code now} (seconds). */
    public final void step(double now) {
        if (silent) {
            return;
        }
        stepDevice(now);
        if (now + 1e-9 >= nextHeartbeat) {
            long uptime = Math.round((now - bootTime) * 1000) & 0xFFFF_FFFFL;
            send(new DeviceMessage.Heartbeat(node.id(), state(), uptime));
            nextHeartbeat += HEARTBEAT_PERIOD;
            if (nextHeartbeat < now) {
                nextHeartbeat = now + HEARTBEAT_PERIOD;
            }
        }
    }

    /** The state the heartbeat reports. */
    protected DeviceMessage.NodeState state() {
        return DeviceMessage.NodeState.OPERATIONAL;
    }

    protected abstract void stepDevice(double now);

    protected final void send(DeviceMessage m) {
        try {
            bus.send(DeviceCodec.encode(m));
            framesSent++;
        } catch (CanBusException e) {
            sendErrors++;
        }
    }

    /** A fixed-rate schedule on simulated time. */
    protected static final class Every {
        private final double period;
        private double next;

        Every(double period, double start) {
            this.period = period;
            this.next = start;
        }

        /** True once per period; catches up by skipping, never by bursting. */
        boolean due(double now) {
            if (now + 1e-9 < next) {
                return false;
            }
            next += period;
            if (next < now) {
                next = now + period;
            }
            return true;
        }
    }
}
