package org.robograph.agent.hw;

import java.util.List;
import java.util.Map;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotModule;
import static org.robograph.agent.hw.CanServerSupport.filter;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;

/** The battery server ({@code robot/battery}): battery frames to {@code battery{percent,voltage,charging}}. */
public final class BatteryServer extends RobotModule {
    private final CanBus bus;
    private final CanServerSupport can;

    public BatteryServer(ModuleContext context, CanBus bus) {
        super(context, "battery");
        this.bus = bus;
        this.can = new CanServerSupport(name(), bus);
    }

    @Override
    protected void onStart() {
        define("battery", Map.of("percent", "number", "voltage", "number", "charging", "boolean"),
                List.of("percent", "voltage", "charging"), true, "Battery charge (%), voltage (V) and whether it is charging at the dock.");
        filter(bus, DeviceCodec.BATTERY_ID);
        bus.onReceive(frame -> execute(() -> can.decode(frame).ifPresent(m -> {
            if (m instanceof DeviceMessage.BatteryStatus b) {
                publish("battery", Map.of("percent", b.percent(), "voltage", b.millivolts() / 1000.0, "charging", b.charging()));
            }
        })));
    }

    @Override
    protected void onClose() {
        bus.close();
    }
}
