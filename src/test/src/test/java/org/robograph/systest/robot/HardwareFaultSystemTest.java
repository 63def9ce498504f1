package org.robograph.systest.robot;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.agent.hw.BaseServer;
import org.robograph.jipc.client.Message;
import org.robograph.sim.kinematics.Pose;

/** A CAN node that goes silent is reported by the base server within its heartbeat timeout. */
@Tag("socket")
class HardwareFaultSystemTest {
    private RobotHarness h;

    @AfterEach
    void tearDown() {
        if (h != null) {
            h.close();
        }
    }

    @Test
    void silentSonarNodeProducesAHardwareFaultWithinItsHeartbeatTimeoutAndRecovers() throws Exception {
        h = RobotHarness.start(new Pose(4, 6, 0));
        h.awaitSimTime(2.0, 10); // the devices are talking, the agent is warm
        double silencedAt = h.system.simulation().call(s -> {
            s.robot(RobotHarness.ROBOT).hardware().silence(DeviceNode.SONAR, true);
            return s.time();
        }).get(5, TimeUnit.SECONDS);
        Message fault = h.await("hardware_fault", d -> "sonar".equals(d.get("node")), 10);
        // detected on the robot's (simulated) clock ...
        double latency = ((Number) fault.data().get("time")).doubleValue() - silencedAt;
        double timeout = BaseServer.HEARTBEAT_TIMEOUT.toMillis() / 1000.0;
        // the last heartbeat came at most one period (0.25 s) before the node fell silent
        assertThat(latency).isBetween(timeout - 0.25, timeout + 0.15);
        // ... and delivered through the broker soon after (bound generous: at 8x, 1 s simulated is 125 ms of a loaded machine)
        assertThat(h.arrivedAt.get(fault.seq()) - silencedAt).isLessThan(timeout + 4);
        assertThat(fault.from()).isEqualTo("r1/base");
        assertThat(h.messages("hardware_fault")).hasSize(1);

        h.system.simulation().call(s -> {
            s.robot(RobotHarness.ROBOT).hardware().silence(DeviceNode.SONAR, false);
            return null;
        }).get(5, TimeUnit.SECONDS);
        h.await("hardware_recovered", d -> "sonar".equals(d.get("node")), 10);
    }
}
