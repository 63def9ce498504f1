package org.robograph.jipc.protocol;

import io.netty.buffer.ByteBuf;
import io.netty.buffer.Unpooled;
import io.netty.channel.embedded.EmbeddedChannel;
import org.junit.jupiter.api.Test;

import java.nio.charset.StandardCharsets;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class FrameDecoderTest {
    private static ByteBuf frame(String json) {
        byte[] b = json.getBytes(StandardCharsets.UTF_8);
        return Unpooled.buffer().writeInt(b.length).writeBytes(b);
    }

    @Test
    void framesSplitAcrossReadsAreReassembled() {
        EmbeddedChannel ch = new EmbeddedChannel(new FrameDecoder(1024, OpParser.CLIENT_FRAMES));
        ByteBuf two = Unpooled.buffer().writeBytes(frame("{\"op\":\"ping\",\"t\":1}"))
                .writeBytes(frame("{\"op\":\"ping\",\"t\":2}"));
        ch.writeInbound(two.readRetainedSlice(7));
        assertThat((Object) ch.readInbound()).isNull();
        ch.writeInbound(two.readRetainedSlice(20));
        ch.writeInbound(two);
        assertThat(((ClientFrame.Ping) ch.readInbound()).t().toString()).isEqualTo("1");
        assertThat(((ClientFrame.Ping) ch.readInbound()).t().toString()).isEqualTo("2");
        assertThat(ch.finish()).isFalse();
    }

    @Test
    void truncatedFrameYieldsNothing() {
        EmbeddedChannel ch = new EmbeddedChannel(new FrameDecoder(1024, OpParser.CLIENT_FRAMES));
        ch.writeInbound(Unpooled.buffer().writeInt(50).writeBytes("{\"op\"".getBytes(StandardCharsets.UTF_8)));
        assertThat((Object) ch.readInbound()).isNull();
        ch.finishAndReleaseAll();
    }

    @Test
    void oversizeLengthFailsOnceThenDiscards() {
        EmbeddedChannel ch = new EmbeddedChannel(new FrameDecoder(1024, OpParser.CLIENT_FRAMES));
        assertThatThrownBy(() -> ch.writeInbound(Unpooled.buffer().writeInt(0x7fffffff).writeLong(1)))
                .isInstanceOf(FrameTooLargeException.class).hasMessageContaining("1024");
        ch.writeInbound(frame("{\"op\":\"ping\",\"t\":1}"));
        assertThat((Object) ch.readInbound()).isNull();
        ch.finishAndReleaseAll();
    }

    @Test
    void badBodyBecomesMalformedFrameAndDecodingGoesOn() {
        EmbeddedChannel ch = new EmbeddedChannel(new FrameDecoder(1024, OpParser.CLIENT_FRAMES));
        ch.writeInbound(Unpooled.buffer().writeBytes(frame("{nope")).writeBytes(frame("{\"op\":\"ping\",\"t\":3}")));
        assertThat(((MalformedFrame) ch.readInbound()).problem().code()).isEqualTo(ErrorCode.BAD_FRAME);
        assertThat((Object) ch.readInbound()).isInstanceOf(ClientFrame.Ping.class);
        ch.finishAndReleaseAll();
    }

    @Test
    void encoderWritesLengthPrefixedJson() {
        EmbeddedChannel ch = new EmbeddedChannel(FrameEncoder.INSTANCE);
        ch.writeOutbound(new ServerFrame.Ack(Id.of("m1"), 3));
        ByteBuf out = ch.readOutbound();
        int len = out.readInt();
        assertThat(out.toString(StandardCharsets.UTF_8)).hasSize(len)
                .isEqualTo("{\"op\":\"ack\",\"mid\":\"m1\",\"delivered\":3}");
        out.release();
    }
}
