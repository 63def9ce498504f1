package org.robograph.jipc.protocol;

import io.netty.buffer.ByteBuf;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.ByteToMessageDecoder;

import java.util.List;

/**
 * Splits the TCP stream into frames: a 4-byte big-endian unsigned length {@code N}, then {@code N} bytes.
 * Without a parser it emits each body as a {@link ByteBuf}; with an {@link OpParser} it parses the body in
 * place (no slice, no copy of the stream) and emits the {@link Frame}, or a {@link MalformedFrame}. A length
 * above {@code maxFrame} raises {@link FrameTooLargeException} once and then discards everything that follows.
 */
public final class FrameDecoder extends ByteToMessageDecoder {
    private final int maxFrame;
    private final OpParser parser;
    private boolean failed;

    /** Emits frame bodies as buffers. */
    public FrameDecoder(int maxFrame) {
        this(maxFrame, null);
    }

    /** Emits parsed frames. */
    public FrameDecoder(int maxFrame, OpParser parser) {
        if (maxFrame < 16) {
            throw new IllegalArgumentException("maxFrame must be at least 16 bytes");
        }
        this.maxFrame = maxFrame;
        this.parser = parser;
    }

    @Override
    protected void decode(ChannelHandlerContext ctx, ByteBuf in, List<Object> out) {
        if (failed) {
            in.skipBytes(in.readableBytes());
            return;
        }
        while (in.readableBytes() >= 4) {
            long length = in.getUnsignedInt(in.readerIndex());
            if (length > maxFrame) {
                failed = true;
                in.skipBytes(in.readableBytes());
                throw new FrameTooLargeException(length, maxFrame);
            }
            if (in.readableBytes() < 4 + length) {
                return;
            }
            in.skipBytes(4);
            if (parser == null) {
                out.add(in.readRetainedSlice((int) length));
            } else {
                int start = in.readerIndex();
                in.skipBytes((int) length);
                try {
                    out.add(parser.parse(in, start, (int) length));
                } catch (ProtocolException e) {
                    out.add(new MalformedFrame(e));
                }
            }
        }
    }
}
