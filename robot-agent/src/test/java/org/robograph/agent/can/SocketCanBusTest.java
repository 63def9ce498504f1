package org.robograph.agent.can;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Test;

class SocketCanBusTest {

    private static boolean kernelHasCan() {
        return Files.isDirectory(Path.of("/proc/net/can"));
    }

    @Test
    void kernelWithoutCanGivesAClearErrorThroughTheRealSocketCall() {
        if (kernelHasCan()) {
            // This kernel does have CAN: the same real call path must then name a missing interface.
            assertThatThrownBy(() -> SocketCanBus.open("rgnosuch0"))
                    .isInstanceOfSatisfying(NativeCanException.class, e -> {
                        assertThat(e.call()).isEqualTo("if_nametoindex");
                        assertThat(e.getMessage()).contains("no network interface 'rgnosuch0'");
                    });
            return;
        }
        assertThatThrownBy(() -> SocketCanBus.open("vcan0"))
                .isInstanceOfSatisfying(NativeCanException.class, e -> {
                    assertThat(e.call()).isEqualTo("socket");
                    assertThat(e.errno()).isEqualTo(NativeCanException.EAFNOSUPPORT);
                    assertThat(e.errorText()).isEqualTo("Address family not supported by protocol");
                    assertThat(e.getMessage())
                            .contains("this kernel has no CAN support")
                            .contains("EAFNOSUPPORT")
                            .contains("--can loopback")
                            .contains("LoopbackCanBus.network().openNode(name)");
                })
                .isInstanceOf(CanBusException.class);
    }

    @Test
    void framesCrossARealVcan0Interface() throws Exception {
        assumeTrue(Files.exists(Path.of("/sys/class/net/vcan0")),
                "not run: no vcan0 interface (/sys/class/net/vcan0 missing); this needs a kernel with CAN "
                        + "support and: modprobe vcan; ip link add dev vcan0 type vcan; ip link set up vcan0");
        try (SocketCanBus a = SocketCanBus.open("vcan0"); SocketCanBus b = SocketCanBus.open("vcan0")) {
            b.setFilters(List.of(CanFilter.standard(0x321), CanFilter.extended(0x1ABCDEF0, CanFrame.MAX_EXTENDED_ID)));
            a.send(CanFrame.standard(0x111, (byte) 9));
            a.send(CanFrame.standard(0x321, (byte) 1, (byte) 2, (byte) 3));
            a.send(CanFrame.extended(0x1ABCDEF0, new byte[8]));
            a.send(CanFrame.remote(0x321, false, 2));
            assertThat(b.receive(Duration.ofSeconds(2))).contains(CanFrame.standard(0x321, (byte) 1, (byte) 2, (byte) 3));
            assertThat(b.receive(Duration.ofSeconds(2))).contains(CanFrame.extended(0x1ABCDEF0, new byte[8]));
            assertThat(b.receive(Duration.ofSeconds(2))).contains(CanFrame.remote(0x321, false, 2));
            assertThat(b.receive(Duration.ofMillis(200))).isEmpty();
        }
    }
}
