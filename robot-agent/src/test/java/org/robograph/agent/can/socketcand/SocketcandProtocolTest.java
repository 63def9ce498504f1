package org.robograph.agent.can.socketcand;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.time.Instant;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robograph.agent.can.CanFrame;

class SocketcandProtocolTest {

    @Test
    void sendElementUsesThreeHexDigitsForStandardAndEightForExtendedIds() {
        assertThat(SocketcandProtocol.send(CanFrame.standard(0x123))).isEqualTo("< send 123 0 >");
        assertThat(SocketcandProtocol.send(CanFrame.extended(0x1AAAAAAA, (byte) 1, (byte) 0xF1)))
                .isEqualTo("< send 1AAAAAAA 2 01 F1 >");
        assertThat(SocketcandProtocol.send(CanFrame.remote(0x12, false, 2))).isEqualTo("< sendrtr 012 2 >");
    }

    @Test
    void sendElementParsesBackToTheFrame() throws Exception {
        assertThat(SocketcandProtocol.parseSend("< send 1AAAAAAA 2 1 F1 >"))
                .isEqualTo(CanFrame.extended(0x1AAAAAAA, (byte) 1, (byte) 0xF1));
        assertThat(SocketcandProtocol.parseSend("< send 00000123 0 >")).isEqualTo(CanFrame.extended(0x123));
        assertThat(SocketcandProtocol.parseSend("< sendrtr 123 4 >")).isEqualTo(CanFrame.remote(0x123, false, 4));
    }

    @Test
    void frameElementCarriesTimestampAndContiguousHexData() {
        assertThat(SocketcandProtocol.frame(CanFrame.standard(0x123, (byte) 0x11, (byte) 0x22, (byte) 0x33, (byte) 0x44),
                Instant.ofEpochSecond(23, 424_242_000))).isEqualTo("< frame 123 23.424242 11223344 >");
    }

    @Test
    void frameElementParsesSpacedAndContiguousData() throws Exception {
        CanFrame f = CanFrame.standard(0x123, (byte) 0x11, (byte) 0x22, (byte) 0x33, (byte) 0x44);
        assertThat(SocketcandProtocol.parseFrame("< frame 123 23.424242 11 22 33 44 >")).isEqualTo(f);
        assertThat(SocketcandProtocol.parseFrame("< frame 123 23.424242 11223344 >")).isEqualTo(f);
        assertThat(SocketcandProtocol.parseFrame("< rtr 123 23.424242 4 >")).isEqualTo(CanFrame.remote(0x123, false, 4));
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "< send 12G 1 00 >|can_id '12G' is not a hex number",
        "< send 123 9 00 >|can_dlc 9 out of range 0..8",
        "< send 123 2 00 >|can_dlc 2 but 1 data bytes",
        "< send 123 1 100 >|data byte 0 is not one byte",
        "< send 123 >|expected '< send can_id can_dlc [data]* >'",
        "< send 800 0 >|CAN id 0x800 out of range",
    })
    void malformedSendIsRejectedWithTheReason(String element, String reason) {
        assertThatThrownBy(() -> SocketcandProtocol.parseSend(element))
                .isInstanceOfSatisfying(SocketcandProtocolException.class, e -> assertThat(e.element()).isEqualTo(element))
                .hasMessageContaining(reason);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "< frame 123 now 11 >|bad timestamp 'now'",
        "< frame 123 1.5 112 >|bad frame data '112'",
        "< frame 123 1.5 112233445566778899 >|expected up to 8 hex bytes",
        "< frame >|expected '< frame can_id secs.usecs [data]* >'",
    })
    void malformedFrameIsRejectedWithTheReason(String element, String reason) {
        assertThatThrownBy(() -> SocketcandProtocol.parseFrame(element))
                .isInstanceOf(SocketcandProtocolException.class).hasMessageContaining(reason);
    }

    @Test
    void elementsAreReadByBracketsNotLines() throws Exception {
        var in = new ByteArrayInputStream("junk< hi >< ok >\n< frame 1 0.0 >".getBytes(StandardCharsets.US_ASCII));
        assertThat(SocketcandProtocol.readElement(in)).contains("< hi >");
        assertThat(SocketcandProtocol.readElement(in)).contains("< ok >");
        assertThat(SocketcandProtocol.readElement(in)).contains("< frame 1 0.0 >");
        assertThat(SocketcandProtocol.readElement(in)).isEmpty();
    }
}
