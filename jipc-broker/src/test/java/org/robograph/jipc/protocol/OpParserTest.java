package org.robograph.jipc.protocol;

import io.netty.buffer.Unpooled;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

import java.nio.charset.StandardCharsets;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class OpParserTest {

    private static Frame parse(String json) throws ProtocolException {
        return OpParser.CLIENT_FRAMES.parse(Unpooled.wrappedBuffer(json.getBytes(StandardCharsets.UTF_8)));
    }

    @Test
    void pubKeepsDataAsRawJsonAndIgnoresFrom() throws Exception {
        Frame f = parse("{\"from\":\"spoof\",\"op\":\"pub\",\"type\":\"T\",\"data\": {\"a\":[1,{\"b\":\"é\"}]} ,\"mid\":7,\"ack\":true}");
        assertThat(f).isInstanceOf(ClientFrame.Pub.class);
        ClientFrame.Pub p = (ClientFrame.Pub) f;
        assertThat(p.data().toString()).isEqualTo("{\"a\":[1,{\"b\":\"é\"}]}");
        assertThat(p.mid()).contains(Id.of(7));
        assertThat(p.ack()).isTrue();
        assertThat(p.to()).isEmpty();
    }

    @Test
    void pingEchoesScalarT() throws Exception {
        assertThat(((ClientFrame.Ping) parse("{\"op\":\"ping\",\"t\":12345}")).t().toString()).isEqualTo("12345");
        assertThat(((ClientFrame.Ping) parse("{\"op\":\"ping\",\"t\":\"x\\\"y\"}")).t().toString()).isEqualTo("\"x\\\"y\"");
    }

    @Test
    void writtenFramesParseBack() throws Exception {
        ClientFrame.Pub pub = new ClientFrame.Pub("robot_pose", RawJson.of("{\"x\":1.5}"),
                java.util.Optional.of(NamePattern.parse("r1/*")), java.util.Optional.of(Id.of("m-1")), true);
        io.netty.buffer.ByteBuf buf = Unpooled.buffer();
        FrameWriter.write(pub, buf);
        assertThat(buf.readInt()).isEqualTo(buf.readableBytes());
        assertThat(OpParser.CLIENT_FRAMES.parse(buf)).isEqualTo(pub);
    }

    @ParameterizedTest(name = "{0} -> {1}")
    @CsvSource(delimiter = '|', quoteCharacter = '\'', value = {
        "[1,2]|bad_frame",
        "'\"str\"'|bad_frame",
        "{\"op\":\"pub\"|bad_frame",
        "{\"op\":\"pub\"} x|bad_frame",
        "{\"op\":\"nope\"}|unknown_op",
        "{\"type\":\"x\"}|missing_field",
        "{\"op\":\"pub\",\"data\":{}}|missing_field",
        "{\"op\":\"pub\",\"type\":\"T\"}|missing_field",
        "{\"op\":\"pub\",\"type\":\"T\",\"data\":[1]}|invalid_field",
        "{\"op\":\"pub\",\"type\":5,\"data\":{}}|invalid_field",
        "{\"op\":\"sub\",\"sid\":\"s\",\"type\":\"*\",\"from\":\"a//b\"}|invalid_field",
        "{\"op\":\"hello\",\"v\":1}|missing_field",
        "{\"op\":\"hello\",\"v\":1,\"name\":\"bad name\"}|invalid_field",
        "{\"op\":\"define\",\"type\":\"T\",\"schema\":{\"fields\":{\"x\":\"complex\"}}}|invalid_schema",
    })
    void badInputIsNamed(String json, String code) {
        assertThatThrownBy(() -> parse(json)).isInstanceOf(ProtocolException.class)
                .extracting(e -> ((ProtocolException) e).code()).isEqualTo(code);
    }

    @Test
    void invalidUtf8IsBadFrame() {
        byte[] b = "{\"op\":\"ping\",\"t\":\"??\"}".getBytes(StandardCharsets.US_ASCII);
        b[18] = (byte) 0xC3;
        b[19] = (byte) 0x28;
        assertThatThrownBy(() -> OpParser.CLIENT_FRAMES.parse(Unpooled.wrappedBuffer(b)))
                .hasMessageContaining("UTF-8");
    }

    @Test
    void hugeNestingIsBadFrame() {
        String deep = "{\"op\":\"pub\",\"type\":\"T\",\"data\":" + "{\"a\":".repeat(5000) + "1" + "}".repeat(5000) + "}";
        assertThatThrownBy(() -> parse(deep)).isInstanceOf(ProtocolException.class)
                .hasMessageContaining("nested");
    }
}
