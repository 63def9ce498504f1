package org.robograph.agent.can;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

class CanBusSpecTest {

    @Test
    void parsesTheThreeForms() {
        assertThat(CanBusSpec.parse("loopback")).isEqualTo(new CanBusSpec.Loopback());
        assertThat(CanBusSpec.parse("socketcan:vcan0")).isEqualTo(new CanBusSpec.SocketCan("vcan0"));
        assertThat(CanBusSpec.parse("socketcand:robot1.local:29536")).isEqualTo(new CanBusSpec.Socketcand("robot1.local", 29536, "can0"));
        assertThat(CanBusSpec.parse("socketcand:127.0.0.1:29536/vcan1")).isEqualTo(new CanBusSpec.Socketcand("127.0.0.1", 29536, "vcan1"));
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "can0", "socketcan:", "socketcand:host", "socketcand:host:port", "socketcand::5"})
    void malformedSpecsAreRefusedListingTheAcceptedForms(String spec) {
        assertThatThrownBy(() -> CanBusSpec.parse(spec))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("loopback | socketcan:IFACE | socketcand:HOST:PORT[/BUS]");
    }
}
