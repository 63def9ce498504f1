package org.robograph.jipc.protocol;

import io.netty.buffer.ByteBuf;
import io.netty.channel.ChannelHandler;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.MessageToMessageDecoder;

import java.util.List;

/**
 * Turns frame bodies into {@link Frame}s with an {@link OpParser}; a body that breaks the protocol
 * becomes a {@link MalformedFrame} so the next handler can answer it and go on. Transport-independent:
 * it is fed by {@link FrameDecoder} on TCP and could be fed by WebSocket text frames.
 */
@ChannelHandler.Sharable
public final class OpDecoder extends MessageToMessageDecoder<ByteBuf> {
    private final OpParser parser;

    public OpDecoder(OpParser parser) {
        super(ByteBuf.class);
        this.parser = parser;
    }

    @Override
    protected void decode(ChannelHandlerContext ctx, ByteBuf body, List<Object> out) {
        try {
            out.add(parser.parse(body));
        } catch (ProtocolException e) {
            out.add(new MalformedFrame(e));
        }
    }
}
