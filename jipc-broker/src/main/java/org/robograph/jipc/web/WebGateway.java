package org.robograph.jipc.web;

import io.netty.bootstrap.ServerBootstrap;
import io.netty.buffer.PooledByteBufAllocator;
import io.netty.channel.Channel;
import io.netty.channel.ChannelOption;
import io.netty.channel.EventLoopGroup;
import io.netty.channel.MultiThreadIoEventLoopGroup;
import io.netty.channel.WriteBufferWaterMark;
import io.netty.channel.nio.NioIoHandler;
import io.netty.channel.socket.nio.NioServerSocketChannel;
import io.netty.util.concurrent.DefaultThreadFactory;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.util.concurrent.TimeUnit;

/**
 * The broker's HTTP port: the web monitor's static files, the world map and nets it draws, and {@code /ws},
 * a WebSocket speaking the JIPC ops (one per text frame) into the same routing core, with the same
 * {@code hello}, access control and limits as TCP. Shares the broker's I/O threads; close it before the broker.
 */
public final class WebGateway implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(WebGateway.class);

    private final EventLoopGroup boss;
    private final Channel serverChannel;

    private WebGateway(EventLoopGroup boss, Channel serverChannel) {
        this.boss = boss;
        this.serverChannel = serverChannel;
    }

    /** Binds the HTTP port on the broker's address. */
    public static WebGateway start(BrokerServer broker, WebConfig web) throws IOException, InterruptedException {
        BrokerConfig c = broker.config();
        WebContent content = WebContent.load(web);
        EventLoopGroup boss = new MultiThreadIoEventLoopGroup(1, new DefaultThreadFactory("jipc-web-accept", true),
                NioIoHandler.newFactory());
        ServerBootstrap b = new ServerBootstrap()
                .group(boss, broker.ioThreads())
                .channel(NioServerSocketChannel.class)
                .option(ChannelOption.SO_BACKLOG, 256)
                .option(ChannelOption.SO_REUSEADDR, true)
                .childOption(ChannelOption.TCP_NODELAY, true)
                .childOption(ChannelOption.ALLOCATOR, PooledByteBufAllocator.DEFAULT)
                .childOption(ChannelOption.WRITE_BUFFER_WATER_MARK,
                        new WriteBufferWaterMark(c.lowWaterMark(), c.highWaterMark()))
                .childHandler(new WebInitializer(broker, content, web.allowedOrigins()));
        try {
            Channel ch = b.bind(new InetSocketAddress(InetAddress.getByName(c.bind()), web.port())).sync().channel();
            LOG.info("event=web_listening address={} tls={} origins={} world={} nets={}", ch.localAddress(),
                    c.tls().isPresent(), web.allowedOrigins(), web.world().isPresent(), web.nets().isPresent());
            return new WebGateway(boss, ch);
        } catch (RuntimeException | InterruptedException e) {
            boss.shutdownGracefully(0, 500, TimeUnit.MILLISECONDS);
            throw e;
        }
    }

    /** The HTTP port actually bound. */
    public int port() {
        return ((InetSocketAddress) serverChannel.localAddress()).getPort();
    }

    /** Stops accepting; open WebSockets are closed with the broker (they run on its threads). */
    @Override
    public void close() {
        serverChannel.close().syncUninterruptibly();
        boss.shutdownGracefully(0, 500, TimeUnit.MILLISECONDS).syncUninterruptibly();
        LOG.info("event=web_stopped");
    }
}
