package org.robograph.agent.hw;

import java.util.List;
import java.util.Map;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RateGate;
import org.robograph.agent.app.RobotModule;
import static org.robograph.agent.hw.CanServerSupport.filter;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;

/** The head server ({@code robot/head}): {@code head_command{pan,tilt}} (degrees) to the pan/tilt unit, {@code head_position} back on change and once a second. */
public final class HeadServer extends RobotModule {
    private final CanBus bus;
    private final CanServerSupport can;
    /** Keep-alive of an unchanged head position, s of robot time. */
    public static final double KEEP_ALIVE = 1.0;
    private final RateGate<DeviceMessage.HeadPosition> gate = new RateGate<>(0, KEEP_ALIVE);

    public HeadServer(ModuleContext context, CanBus bus) {
        super(context, "head");
        this.bus = bus;
        this.can = new CanServerSupport(name(), bus);
    }

    @Override
    protected void onStart() {
        define("head_position", Map.of("pan", "number", "tilt", "number", "moving", "boolean"), List.of("pan", "tilt"),
                true, "Pan/tilt of the head in degrees (+pan = left, +tilt = up): on change (10 Hz while moving), 1 Hz while still.");
        on("head_command", m -> {
            int pan = (int) Math.round(Math.max(-327, Math.min(327, number(m.data(), "pan", 0))) * 100);
            int tilt = (int) Math.round(Math.max(-327, Math.min(327, number(m.data(), "tilt", 0))) * 100);
            can.send(new DeviceMessage.HeadCommand(pan, tilt));
        });
        filter(bus, DeviceCodec.HEAD_POSITION_ID);
        bus.onReceive(frame -> can.decode(frame).ifPresent(m -> {
            if (m instanceof DeviceMessage.HeadPosition p) {
                position(p);
            }
        }));
    }

    /** On the receive thread: the 10 Hz frames go out when the head moved, and once a second while it stands. */
    private synchronized void position(DeviceMessage.HeadPosition p) {
        if (gate.offer(p, now())) {
            execute(() -> publish("head_position", Map.of("pan", p.panCentideg() / 100.0, "tilt", p.tiltCentideg() / 100.0,
                    "moving", p.moving())));
        }
    }

    @Override
    protected void onClose() {
        bus.close();
    }
}
