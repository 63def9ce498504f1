package org.robograph.jipc.protocol;

import io.netty.buffer.ByteBuf;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.ByteToMessageDecoder;

import java.util.List;

/**
 * Splits the TCP stream into frame bodies: a 4-byte big-endian unsigned length {@code N}, then {@code N}
 * bytes. Emits each body as a {@link ByteBuf} (JSON, not yet parsed). A length above {@code maxFrame}
 * raises {@link FrameTooLargeException} once and then discards everything that follows.
 */
public final class FrameDecoder extends ByteToMessageDecoder {
    private final int maxFrame;
    private boolean failed;

    public FrameDecoder(int maxFrame) {
        if (maxFrame < 16) {
            throw new IllegalArgumentException("maxFrame must be at least 16 bytes");
        }
        this.maxFrame = maxFrame;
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
            out.add(in.readRetainedSlice((int) length));
        }
    }
}
