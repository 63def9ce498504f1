package org.robograph.jipc.protocol;

import com.code_intelligence.jazzer.junit.FuzzTest;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.Unpooled;
import io.netty.channel.embedded.EmbeddedChannel;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Jazzer fuzz test of the frame decoder and the op parser. In a plain {@code mvn verify} Jazzer runs in
 * regression mode: only the seed inputs under {@code src/test/resources/.../FrameFuzzTestInputs/} (a
 * bounded set), no agent needed. With {@code JAZZER_FUZZ=1} it fuzzes for {@code maxDuration}.
 */
class FrameFuzzTest {

    @FuzzTest(maxDuration = "30s")
    void decoderAndParserNeverFailOtherThanByProtocolErrors(byte[] input) {
        checkOne(input);
    }

    /** The property every input must satisfy; shared with {@link FrameMutationTest}'s bounded CI run. */
    static void checkOne(byte[] input) {
        EmbeddedChannel ch = new EmbeddedChannel(new FrameDecoder(4096, OpParser.CLIENT_FRAMES));
        ByteBuf in = Unpooled.buffer(Math.max(1, input.length)).writeBytes(input);
        try {
            ch.writeInbound(in);
        } catch (FrameTooLargeException expected) {
            // announced as frame_too_large, connection closed
        }
        Object o;
        while ((o = ch.readInbound()) != null) {
            assertThat(o).isInstanceOfAny(ClientFrame.class, MalformedFrame.class);
        }
        ch.finishAndReleaseAll();
        assertThat(in.refCnt()).isZero();
        for (OpParser parser : new OpParser[] {OpParser.CLIENT_FRAMES, OpParser.SERVER_FRAMES}) {
            try {
                Frame f = parser.parse(input);
                ByteBuf out = Unpooled.buffer();
                FrameWriter.write(f, out);
                out.release();
            } catch (ProtocolException expected) {
                assertThat(expected.code()).isNotBlank();
            }
        }
    }
}
