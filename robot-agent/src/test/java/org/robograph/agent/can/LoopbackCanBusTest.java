package org.robograph.agent.can;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Clock;
import java.time.Duration;
import java.time.Instant;
import java.time.ZoneId;
import java.time.ZoneOffset;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;

class LoopbackCanBusTest {

    private static final Duration NO_WAIT = Duration.ZERO;

    @Test
    void everyNodeButTheSenderReceivesAFrame() throws Exception {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus b = net.openNode("b");
            LoopbackCanBus c = net.openNode("c");
            a.send(CanFrame.standard(0x10, (byte) 1));
            assertThat(b.receive(NO_WAIT)).contains(CanFrame.standard(0x10, (byte) 1));
            assertThat(c.receive(NO_WAIT)).contains(CanFrame.standard(0x10, (byte) 1));
            assertThat(a.receive(NO_WAIT)).isEmpty();
        }
    }

    @Test
    void filtersAreApplyPerNode() throws Exception {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus b = net.openNode("b");
            b.setFilters(List.of(CanFilter.standard(0x181)));
            a.send(CanFrame.standard(0x182));
            a.send(CanFrame.standard(0x181));
            assertThat(b.receive(NO_WAIT)).contains(CanFrame.standard(0x181));
            assertThat(b.receive(NO_WAIT)).isEmpty();
        }
    }

    @Test
    void emptyFilterListRejectsEverything() throws Exception {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus b = net.openNode("b");
            b.setFilters(List.of());
            a.send(CanFrame.standard(1));
            assertThat(b.receive(NO_WAIT)).isEmpty();
        }
    }

    @Test
    void listenerReceivesFramesUntilItsRegistrationIsClosed() throws Exception {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus b = net.openNode("b");
            List<CanFrame> got = new CopyOnWriteArrayList<>();
            CanBus.Registration r = b.onReceive(got::add);
            a.send(CanFrame.standard(1));
            r.close();
            a.send(CanFrame.standard(2));
            assertThat(got).containsExactly(CanFrame.standard(1));
            assertThat(b.receive(NO_WAIT)).contains(CanFrame.standard(2));
        }
    }

    @Test
    void framesSentFromAListenerArriveAfterTheCurrentOne() throws Exception {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus echo = net.openNode("echo");
            LoopbackCanBus watcher = net.openNode("watcher");
            echo.onReceive(f -> {
                if (f.id() == 1) {
                    try {
                        echo.send(CanFrame.standard(2));
                    } catch (CanBusException e) {
                        throw new IllegalStateException(e);
                    }
                }
            });
            List<Integer> order = new ArrayList<>();
            watcher.onReceive(f -> order.add(f.id()));
            a.send(CanFrame.standard(1));
            assertThat(order).containsExactly(1, 2);
            assertThat(a.receive(NO_WAIT)).contains(CanFrame.standard(2));
        }
    }

    @Test
    void closeWakesABlockedReceiveWithEmpty() throws Exception {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus b = net.openNode("b");
            b.close();
            assertThat(b.receive(Duration.ofSeconds(5))).isEmpty();
            assertThatThrownBy(() -> b.send(CanFrame.standard(1))).isInstanceOf(CanBusException.class)
                    .hasMessageContaining("closed");
        }
    }

    @Test
    void fullReceiveQueueDropsTheOldestFrameAndCountsAnOverrun() throws Exception {
        try (LoopbackCanBus.Network net = LoopbackCanBus.network()) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus b = net.openNode("b", 2);
            for (int i = 1; i <= 3; i++) {
                a.send(CanFrame.standard(i));
            }
            assertThat(b.overruns()).isEqualTo(1);
            assertThat(b.receive(NO_WAIT).map(CanFrame::id)).contains(2);
        }
    }

    @Test
    void frameBitsIncludeWorstCaseStuffing() {
        assertThat(LoopbackCanBus.frameBits(CanFrame.standard(1, new byte[8]))).isEqualTo(135);
        assertThat(LoopbackCanBus.frameBits(CanFrame.standard(1))).isEqualTo(55);
        assertThat(LoopbackCanBus.frameBits(CanFrame.extended(1, new byte[8]))).isEqualTo(160);
    }

    @Test
    void aFrameOnALimitedBusArrivesWhenItsLastBitIsOnTheWire() throws Exception {
        VirtualClock clock = new VirtualClock();
        try (LoopbackCanBus.Network net = LoopbackCanBus.network(1_000_000, clock)) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus b = net.openNode("b");
            a.send(CanFrame.standard(1, new byte[8]));
            assertThat(b.receive(NO_WAIT)).isEmpty();
            clock.advance(Duration.ofNanos(134_000));
            net.deliverDue();
            assertThat(b.receive(NO_WAIT)).isEmpty();
            clock.advance(Duration.ofNanos(1_000));
            net.deliverDue();
            assertThat(b.receive(NO_WAIT)).isPresent();
        }
    }

    @Test
    void aFloodShowsUpAsDeliveryDelayAndFullBusLoad() throws Exception {
        VirtualClock clock = new VirtualClock();
        try (LoopbackCanBus.Network net = LoopbackCanBus.network(1_000_000, clock)) {
            LoopbackCanBus a = net.openNode("a");
            LoopbackCanBus b = net.openNode("b");
            for (int i = 0; i < 1000; i++) {
                a.send(CanFrame.standard(0x300, new byte[8]));
            }
            clock.advance(Duration.ofMillis(10));
            net.deliverDue();
            int delivered = 0;
            while (b.receive(NO_WAIT).isPresent()) {
                delivered++;
            }
            assertThat(delivered).isEqualTo(10_000_000 / 135_000);
            LoopbackCanBus.Stats stats = net.stats();
            assertThat(stats.busLoadPercent()).isCloseTo(100.0, org.assertj.core.data.Offset.offset(0.01));
            assertThat(stats.framesSent()).isEqualTo(1000);
            assertThat(stats.waiting()).isEqualTo(1000 - delivered);
            assertThat(net.nextDelivery()).isPresent();
        }
    }

    @Test
    void busLoadIsTheShareOfTimeTheBusWasBusy() throws Exception {
        VirtualClock clock = new VirtualClock();
        try (LoopbackCanBus.Network net = LoopbackCanBus.network(1_000_000, clock)) {
            LoopbackCanBus a = net.openNode("a");
            net.openNode("b");
            for (int i = 0; i < 10; i++) {
                a.send(CanFrame.standard(1, new byte[8]));
                clock.advance(Duration.ofNanos(1_350_000));
                net.deliverDue();
            }
            assertThat(net.stats().busLoadPercent()).isCloseTo(10.0, org.assertj.core.data.Offset.offset(0.01));
        }
    }

    @Test
    void lowerIdentifierWinsArbitrationAgainstAWaitingFlood() throws Exception {
        VirtualClock clock = new VirtualClock();
        try (LoopbackCanBus.Network net = LoopbackCanBus.network(1_000_000, clock)) {
            LoopbackCanBus flooder = net.openNode("flooder");
            LoopbackCanBus urgent = net.openNode("urgent");
            LoopbackCanBus b = net.openNode("b");
            for (int i = 0; i < 100; i++) {
                flooder.send(CanFrame.standard(0x600, new byte[8]));
            }
            urgent.send(CanFrame.standard(0x080));
            clock.advance(Duration.ofMillis(1));
            net.deliverDue();
            List<Integer> ids = new ArrayList<>();
            Optional<CanFrame> f;
            while ((f = b.receive(NO_WAIT)).isPresent()) {
                ids.add(f.get().id());
            }
            assertThat(ids.subList(0, 2)).containsExactly(0x600, 0x080);
        }
    }

    /** A clock that moves only when told to. */
    static final class VirtualClock extends Clock {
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
