package org.robograph.jipc.broker;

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
import org.robograph.jipc.broker.acl.AccessRule;
import org.robograph.jipc.broker.acl.AclHandler;
import org.robograph.jipc.protocol.ErrorCode;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.UnknownHostException;
import java.util.concurrent.TimeUnit;

/** Starts and stops a JIPC broker on a TCP port. */
public final class BrokerServer implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(BrokerServer.class);

    private final BrokerConfig config;
    private final Broker broker;
    private EventLoopGroup boss;
    private EventLoopGroup workers;
    private Channel serverChannel;
    private AclHandler acl;

    private BrokerServer(BrokerConfig config) {
        this.config = config;
        this.broker = new Broker(config);
    }

    /**
     * Binds and starts serving. Refuses the open broker (no ACL) on a non-loopback address unless
     * {@code insecure} is set.
     */
    public static BrokerServer start(BrokerConfig config) throws InterruptedException, UnknownHostException {
        InetAddress address = InetAddress.getByName(config.bind());
        if (config.acl().isEmpty() && !address.isLoopbackAddress() && !config.insecure()) {
            throw new IllegalArgumentException("refusing to serve without an ACL file on " + config.bind()
                    + ": bind to a loopback address, give --acl FILE, or pass --insecure");
        }
        BrokerServer server = new BrokerServer(config);
        server.bind(new InetSocketAddress(address, config.port()));
        return server;
    }

    private void bind(InetSocketAddress address) throws InterruptedException {
        boss = new MultiThreadIoEventLoopGroup(1, new DefaultThreadFactory("jipc-accept", true),
                NioIoHandler.newFactory());
        int threads = config.ioThreads() > 0 ? config.ioThreads()
                : Math.max(1, Runtime.getRuntime().availableProcessors() / 2);
        workers = new MultiThreadIoEventLoopGroup(threads, new DefaultThreadFactory("jipc-io", true),
                NioIoHandler.newFactory());
        acl = config.acl().map(policy -> new AclHandler(policy, AccessRule.BY_PERMISSIONS,
                (principal, frame, reason) -> {
                    if (principal.isPresent()) {
                        broker.metrics().refusals.increment();
                    } else {
                        broker.metrics().unauthorized.increment();
                    }
                })).orElse(null);
        ServerBootstrap b = new ServerBootstrap()
                .group(boss, workers)
                .channel(NioServerSocketChannel.class)
                .option(ChannelOption.SO_BACKLOG, 1024)
                .option(ChannelOption.SO_REUSEADDR, true)
                .childOption(ChannelOption.TCP_NODELAY, true)
                .childOption(ChannelOption.ALLOCATOR, PooledByteBufAllocator.DEFAULT)
                .childOption(ChannelOption.WRITE_BUFFER_WATER_MARK,
                        new WriteBufferWaterMark(config.lowWaterMark(), config.highWaterMark()))
                .childHandler(new BrokerInitializer(broker, acl));
        try {
            serverChannel = b.bind(address).sync().channel();
        } catch (RuntimeException | InterruptedException e) {
            shutdownGroups();
            throw e;
        }
        LOG.info("event=listening address={} tls={} acl={} maxFrame={}", serverChannel.localAddress(),
                config.tls().isPresent(), config.acl().isPresent(), config.maxFrame());
    }

    /** The port actually bound (useful with port 0). */
    public int port() {
        return ((InetSocketAddress) serverChannel.localAddress()).getPort();
    }

    public BrokerMetrics metrics() {
        return broker.metrics();
    }

    public BrokerConfig config() {
        return config;
    }

    /** The I/O threads, for another transport (the web gateway) to share. */
    public EventLoopGroup ioThreads() {
        return workers;
    }

    /** The access-control stage (sharable) every transport puts before {@link #newConnectionHandler()}. */
    public java.util.Optional<AclHandler> aclHandler() {
        return java.util.Optional.ofNullable(acl);
    }

    /**
     * The last stage of another transport's pipeline: {@code hello} first, then every frame to the broker.
     * It expects parsed {@code ClientFrame}s (or {@code MalformedFrame}s) inbound and writes {@code ServerFrame}s
     * and length-prefixed {@code ByteBuf}s outbound.
     */
    public io.netty.channel.ChannelHandler newConnectionHandler() {
        return new BrokerHandler(broker);
    }

    /** The routing core, for another transport to attach to. */
    public Broker broker() {
        return broker;
    }

    /**
     * Graceful shutdown: stop accepting, tell every client {@code error shutdown}, close the connections and
     * stop the threads.
     */
    @Override
    public void close() {
        if (serverChannel == null) {
            return;
        }
        serverChannel.close().syncUninterruptibly();
        for (ClientSession s : broker.sessions()) {
            s.channel().eventLoop().execute(() -> s.closeWith(Broker.error(ErrorCode.SHUTDOWN,
                    "broker shutting down", null)));
        }
        shutdownGroups();
        LOG.info("event=stopped");
        serverChannel = null;
    }

    private void shutdownGroups() {
        if (workers != null) {
            workers.shutdownGracefully(50, 2000, TimeUnit.MILLISECONDS).syncUninterruptibly();
        }
        if (boss != null) {
            boss.shutdownGracefully(0, 500, TimeUnit.MILLISECONDS).syncUninterruptibly();
        }
    }

    /** Closes every client connection at once without a goodbye, as a crash would; the server keeps running. */
    public void dropAllConnections() {
        for (ClientSession s : broker.sessions()) {
            s.channel().close();
        }
    }

    /** Names of connected clients. */
    public java.util.List<String> clientNames() {
        return broker.clientNames();
    }
}
