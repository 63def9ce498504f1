package org.robograph.jipc.broker;

import io.netty.channel.ChannelInitializer;
import io.netty.channel.ChannelPipeline;
import io.netty.channel.socket.SocketChannel;
import io.netty.handler.timeout.IdleStateHandler;
import org.robograph.jipc.broker.acl.AclHandler;
import org.robograph.jipc.protocol.FrameDecoder;
import org.robograph.jipc.protocol.FrameEncoder;
import org.robograph.jipc.protocol.OpParser;

import java.util.concurrent.TimeUnit;

/**
 * The broker's pipeline, top (network) to bottom (behaviour):
 * TLS, idle timeout, length-prefixed framing parsed into ops, frame encoder, access control, the broker.
 */
final class BrokerInitializer extends ChannelInitializer<SocketChannel> {
    private final Broker broker;
    private final AclHandler acl;

    BrokerInitializer(Broker broker, AclHandler acl) {
        this.broker = broker;
        this.acl = acl;
    }

    @Override
    protected void initChannel(SocketChannel ch) {
        BrokerConfig c = broker.config();
        ChannelPipeline p = ch.pipeline();
        c.tls().ifPresent(tls -> p.addLast("tls", tls.newHandler(ch.alloc())));
        p.addLast("idle", new IdleStateHandler(c.idleTimeout().toMillis(), 0, 0, TimeUnit.MILLISECONDS));
        p.addLast("frames", new FrameDecoder(c.maxFrame(), OpParser.CLIENT_FRAMES));
        p.addLast("encoder", FrameEncoder.INSTANCE);
        if (acl != null) {
            p.addLast("acl", acl);
        }
        p.addLast("broker", new BrokerHandler(broker));
    }
}
