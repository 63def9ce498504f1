package org.robograph.jipc.web;

import io.netty.buffer.ByteBuf;
import io.netty.channel.ChannelHandler;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.MessageToMessageCodec;
import io.netty.handler.codec.http.websocketx.BinaryWebSocketFrame;
import io.netty.handler.codec.http.websocketx.TextWebSocketFrame;
import io.netty.handler.codec.http.websocketx.WebSocketFrame;
import io.netty.util.ReferenceCountUtil;
import org.robograph.jipc.protocol.ErrorCode;
import org.robograph.jipc.protocol.Frame;
import org.robograph.jipc.protocol.FrameWriter;
import org.robograph.jipc.protocol.MalformedFrame;
import org.robograph.jipc.protocol.ProtocolException;

import java.util.List;

/**
 * JIPC over WebSocket: a text frame's payload is one op's JSON body (handed on as a {@link ByteBuf} for the
 * {@code OpDecoder}); a binary frame is a protocol error. Outbound, the broker's own frames are written as
 * JSON bodies and already-encoded messages (length prefix + body, shared by every receiver) lose their
 * 4-byte prefix; each becomes one text frame.
 */
@ChannelHandler.Sharable
final class WebSocketFrameCodec extends MessageToMessageCodec<WebSocketFrame, Object> {
    static final WebSocketFrameCodec INSTANCE = new WebSocketFrameCodec();

    private WebSocketFrameCodec() {
        super(WebSocketFrame.class, Object.class);
    }

    @Override
    public boolean acceptOutboundMessage(Object msg) {
        return msg instanceof Frame || msg instanceof ByteBuf;
    }

    @Override
    protected void decode(ChannelHandlerContext ctx, WebSocketFrame frame, List<Object> out) {
        if (frame instanceof TextWebSocketFrame) {
            out.add(frame.content().retain());
        } else if (frame instanceof BinaryWebSocketFrame) {
            out.add(new MalformedFrame(new ProtocolException(ErrorCode.BAD_FRAME,
                    "binary frames are not accepted: send one JSON op per text frame")));
        } else {
            out.add(ReferenceCountUtil.retain(frame));
        }
    }

    @Override
    protected void encode(ChannelHandlerContext ctx, Object msg, List<Object> out) {
        if (msg instanceof ByteBuf framed) {
            out.add(new TextWebSocketFrame(framed.retainedSlice(framed.readerIndex() + 4, framed.readableBytes() - 4)));
        } else {
            ByteBuf body = ctx.alloc().ioBuffer(256);
            try {
                FrameWriter.writeBody((Frame) msg, body);
            } catch (RuntimeException e) {
                body.release();
                throw e;
            }
            out.add(new TextWebSocketFrame(body));
        }
    }
}
