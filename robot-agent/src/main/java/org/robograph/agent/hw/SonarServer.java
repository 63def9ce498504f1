package org.robograph.agent.hw;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Map;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotModule;
import static org.robograph.agent.hw.CanServerSupport.filter;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;

/**
 * The sonar server ({@code robot/sonar}): collects the ring's range frames and publishes
 * {@code sonar{ranges}} (metres from the sensor face, {@code null} for no echo; sensor i looks at
 * 2&pi;i/n from the heading) each time the last sensor's frame completes a ring (10 Hz on the simulated
 * robot).
 */
public final class SonarServer extends RobotModule {
    private final CanBus bus;
    private final CanServerSupport can;
    private final int[] mm;

    public SonarServer(ModuleContext context, CanBus bus, RobotGeometry geometry) {
        super(context, "sonar");
        this.bus = bus;
        this.can = new CanServerSupport(name(), bus);
        this.mm = new int[geometry.sonarCount()];
        Arrays.fill(mm, DeviceMessage.SonarRanges.NO_ECHO);
    }

    @Override
    protected void onStart() {
        define("sonar", Map.of("ranges", "list"), List.of("ranges"), true,
                "Sonar ring ranges in m from each sensor face (null: no echo); sensor i faces 2*pi*i/n from the heading.");
        filter(bus, DeviceCodec.SONAR_ID);
        // the ring is put together on the receive thread: one task for the lane per ring, not per frame
        bus.onReceive(frame -> can.decode(frame).ifPresent(m -> {
            if (m instanceof DeviceMessage.SonarRanges s) {
                onRanges(s);
            }
        }));
    }

    private synchronized void onRanges(DeviceMessage.SonarRanges s) {
        int[] r = s.rangesMm();
        for (int i = 0; i < r.length && s.firstSensor() + i < mm.length; i++) {
            mm[s.firstSensor() + i] = r[i];
        }
        if (s.firstSensor() + r.length >= mm.length) {
            List<Object> ranges = new ArrayList<>(mm.length);
            for (int v : mm) {
                ranges.add(v == DeviceMessage.SonarRanges.NO_ECHO ? null : v / 1000.0);
            }
            execute(() -> publish("sonar", Map.of("ranges", ranges)));
        }
    }

    @Override
    protected void onClose() {
        bus.close();
    }
}
