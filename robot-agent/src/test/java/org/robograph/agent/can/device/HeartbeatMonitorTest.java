package org.robograph.agent.can.device;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.time.ZoneId;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.agent.can.device.DeviceMessage.Heartbeat;
import org.robograph.agent.can.device.DeviceMessage.NodeState;

class HeartbeatMonitorTest {
    private final ManualClock clock = new ManualClock();
    private final List<String> events = new ArrayList<>();
    private HeartbeatMonitor monitor;

    @BeforeEach
    void setUp() {
        monitor = new HeartbeatMonitor(clock, new HeartbeatMonitor.Listener() {
            @Override
            public void silent(int nodeId, Duration silentFor) {
                events.add("silent " + nodeId + " " + silentFor.toMillis());
            }

            @Override
            public void recovered(int nodeId) {
                events.add("recovered " + nodeId);
            }
        });
        monitor.watch(1, Duration.ofSeconds(1));
        monitor.watch(2, Duration.ofMillis(500));
    }

    @Test
    void nodeSendingHeartbeatsInTimeIsNotReported() {
        for (int i = 0; i < 10; i++) {
            clock.advance(Duration.ofMillis(400));
            monitor.onFrame(DeviceCodec.encode(new Heartbeat(1, NodeState.OPERATIONAL, i)));
            monitor.onFrame(DeviceCodec.encode(new Heartbeat(2, NodeState.OPERATIONAL, i)));
            monitor.check();
        }
        assertThat(events).isEmpty();
    }

    @Test
    void silentNodeIsReportedOnceAfterItsTimeout() {
        clock.advance(Duration.ofMillis(500));
        monitor.check();
        assertThat(events).isEmpty();
        clock.advance(Duration.ofMillis(1));
        monitor.check();
        clock.advance(Duration.ofMillis(100));
        monitor.check();
        assertThat(events).containsExactly("silent 2 501");
        assertThat(monitor.silentNodes()).containsExactly(2);
    }

    @Test
    void eachNodeHasItsOwnTimeout() {
        monitor.heartbeat(2);
        clock.advance(Duration.ofMillis(1200));
        monitor.check();
        assertThat(events).containsExactly("silent 1 1200", "silent 2 1200");
    }

    @Test
    void reportedNodeThatSpeaksAgainRecovers() {
        clock.advance(Duration.ofSeconds(2));
        monitor.check();
        monitor.onFrame(DeviceCodec.encode(new Heartbeat(2, NodeState.OPERATIONAL, 0)));
        assertThat(events).containsExactly("silent 1 2000", "silent 2 2000", "recovered 2");
        assertThat(monitor.silentNodes()).containsExactly(1);
    }

    @Test
    void nextDeadlineIsTheEarliestUnreportedTimeout() {
        Instant start = clock.instant();
        assertThat(monitor.nextDeadline()).contains(start.plusMillis(500));
        clock.advance(Duration.ofMillis(600));
        monitor.check();
        assertThat(monitor.nextDeadline()).contains(start.plusSeconds(1));
    }

    @Test
    void framesOfUnwatchedNodesAndOtherIdsAreIgnored() {
        monitor.onFrame(DeviceCodec.encode(new Heartbeat(9, NodeState.OPERATIONAL, 0)));
        monitor.onFrame(org.robograph.agent.can.CanFrame.standard(0x181, new byte[8]));
        clock.advance(Duration.ofMillis(400));
        monitor.check();
        assertThat(events).isEmpty();
    }

    static final class ManualClock extends Clock {
        private Instant now = Instant.parse("2024-01-01T00:00:00Z");

        void advance(Duration d) {
            now = now.plus(d);
        }

        @Override
        public ZoneId getZone() {
            return ZoneOffset.UTC;
        }

        @Override
        public Clock withZone(ZoneId zone) {
            return this;
        }

        @Override
        public Instant instant() {
            return now;
        }
    }
}
