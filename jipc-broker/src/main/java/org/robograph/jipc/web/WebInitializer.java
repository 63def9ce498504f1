package org.robograph.jipc.web;

import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.channel.ChannelInitializer;
import io.netty.channel.ChannelPipeline;
import io.netty.channel.socket.SocketChannel;
import io.netty.handler.codec.http.HttpObjectAggregator;
import io.netty.handler.codec.http.HttpServerCodec;
import io.netty.handler.codec.http.websocketx.WebSocketDecoderConfig;
import io.netty.handler.codec.http.websocketx.WebSocketFrameAggregator;
import io.netty.handler.codec.http.websocketx.WebSocketServerProtocolConfig;
import io.netty.handler.codec.http.websocketx.WebSocketServerProtocolHandler;
import io.netty.handler.timeout.IdleStateHandler;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.protocol.OpDecoder;
import org.robograph.jipc.protocol.OpParser;

import java.util.List;
import java.util.concurrent.TimeUnit;

/**
 * The gateway's pipeline, top (network) to bottom: TLS (when the broker has it), idle timeout, HTTP codec and
 * aggregator, {@link WebRequestHandler} (files, Origin check), the WebSocket handshake on {@code /ws}. Once the
 * handshake is done the HTTP part is replaced by: WebSocket frame aggregation, {@link WebSocketFrameCodec}
 * (one text frame per op), {@link OpDecoder}, the broker's access control and connection handler — the
 * same stages as on TCP.
 */
final class WebInitializer extends ChannelInitializer<SocketChannel> {
    private static final OpDecoder OPS = new OpDecoder(OpParser.CLIENT_FRAMES);

    private final BrokerServer broker;
    private final WebContent content;
    private final List<String> allowedOrigins;

    WebInitializer(BrokerServer broker, WebContent content, List<String> allowedOrigins) {
        this.broker = broker;
        this.content = content;
        this.allowedOrigins = allowedOrigins;
    }

    @Override
    protected void initChannel(SocketChannel ch) {
        BrokerConfig c = broker.config();
        ChannelPipeline p = ch.pipeline();
        c.tls().ifPresent(tls -> p.addLast("tls", tls.newHandler(ch.alloc())));
        p.addLast("idle", new IdleStateHandler(c.idleTimeout().toMillis(), 0, 0, TimeUnit.MILLISECONDS));
        p.addLast("http", new HttpServerCodec(4096, 8192, 8192));
        p.addLast("aggregator", new HttpObjectAggregator(8192));
        p.addLast("requests", new WebRequestHandler(content, allowedOrigins, c.tls().isPresent()));
        p.addLast("websocket", new WebSocketServerProtocolHandler(WebSocketServerProtocolConfig.newBuilder()
                .websocketPath("/ws")
                .checkStartsWith(false)
                .handshakeTimeoutMillis(c.helloTimeout().toMillis())
                .decoderConfig(WebSocketDecoderConfig.newBuilder().maxFramePayloadLength(c.maxFrame())
                        .allowExtensions(false).build())
                .build()));
        p.addLast("upgrade", new Upgrade());
    }

    /** Turns the channel into a JIPC connection when the WebSocket handshake completes. */
    private final class Upgrade extends ChannelInboundHandlerAdapter {
        @Override
        public void userEventTriggered(ChannelHandlerContext ctx, Object evt) {
            if (evt instanceof WebSocketServerProtocolHandler.HandshakeComplete) {
                ChannelPipeline p = ctx.pipeline();
                p.remove("requests");
                p.addAfter("upgrade", "frames", new WebSocketFrameAggregator(broker.config().maxFrame()));
                p.addAfter("frames", "codec", WebSocketFrameCodec.INSTANCE);
                p.addAfter("codec", "ops", OPS);
                String last = "ops";
                if (broker.aclHandler().isPresent()) {
                    p.addAfter(last, "acl", broker.aclHandler().get());
                    last = "acl";
                }
                p.addAfter(last, "broker", broker.newConnectionHandler());
                p.remove(this);
                // the connection starts now for the broker: hello timeout, connection count
                p.context("frames").fireChannelActive();
                return;
            }
            ctx.fireUserEventTriggered(evt);
        }
    }
}
