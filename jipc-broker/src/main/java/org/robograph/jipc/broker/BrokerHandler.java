package org.robograph.jipc.broker;

import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.handler.ssl.SslHandshakeCompletionEvent;
import io.netty.handler.timeout.IdleStateEvent;
import io.netty.util.concurrent.ScheduledFuture;
import org.robograph.jipc.broker.acl.Principal;
import org.robograph.jipc.protocol.ClientFrame;
import org.robograph.jipc.protocol.ErrorCode;
import org.robograph.jipc.protocol.FrameTooLargeException;
import org.robograph.jipc.protocol.MalformedFrame;
import org.robograph.jipc.protocol.ProtocolException;
import org.robograph.jipc.protocol.ServerFrame;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.util.UUID;
import java.util.concurrent.TimeUnit;

/**
 * The life of one connection: {@code hello} first, then every frame to the {@link Broker}; bad frames
 * answered with {@code error} (and the connection closed after too many in a row), idle and hello
 * timeouts, and one flush per read batch for every client written to.
 */
final class BrokerHandler extends ChannelInboundHandlerAdapter {
    private static final Logger LOG = LoggerFactory.getLogger(BrokerHandler.class);
    static final String SERVER = "jipc-broker/0.1";

    private final Broker broker;
    private ClientSession session;
    private int consecutiveErrors;
    private ScheduledFuture<?> helloTimeout;
    private boolean closing;

    BrokerHandler(Broker broker) {
        this.broker = broker;
    }

    @Override
    public void channelActive(ChannelHandlerContext ctx) {
        broker.metrics().connections.incrementAndGet();
        broker.metrics().connectionsTotal.increment();
        long ms = broker.config().helloTimeout().toMillis();
        helloTimeout = ctx.executor().schedule(() -> {
            if (session == null && ctx.channel().isActive()) {
                LOG.info("event=hello_timeout remote={}", ctx.channel().remoteAddress());
                closeWith(ctx, ErrorCode.IDLE_TIMEOUT, "no hello within " + ms + " ms", "hello");
            }
        }, ms, TimeUnit.MILLISECONDS);
        ctx.fireChannelActive();
    }

    @Override
    public void channelRead(ChannelHandlerContext ctx, Object msg) {
        if (closing) {
            return;
        }
        if (msg instanceof MalformedFrame bad) {
            malformed(ctx, bad.problem());
            return;
        }
        if (!(msg instanceof ClientFrame frame)) {
            ctx.fireChannelRead(msg);
            return;
        }
        consecutiveErrors = 0;
        if (session == null) {
            if (frame instanceof ClientFrame.Hello hello) {
                hello(ctx, hello);
            } else {
                broker.metrics().protocolErrors.increment();
                closeWith(ctx, ErrorCode.HELLO_REQUIRED, "the first frame must be hello, got " + frame.op(), frame.op());
            }
            return;
        }
        broker.handle(session, frame, ctx.alloc());
    }

    private void hello(ChannelHandlerContext ctx, ClientFrame.Hello hello) {
        if (hello.version() != 1) {
            closeWith(ctx, ErrorCode.UNSUPPORTED_VERSION, "this broker speaks version 1, not " + hello.version(),
                    "hello");
            return;
        }
        Principal principal = ctx.channel().attr(Principal.KEY).get();
        if (principal == null) {
            if (broker.config().acl().isPresent()) {
                closeWith(ctx, ErrorCode.UNAUTHORIZED, "not authenticated", "hello");
                return;
            }
            principal = Principal.open(hello.name());
        }
        ClientSession s = new ClientSession(ctx.channel(), principal, UUID.randomUUID().toString().substring(0, 8),
                broker.metrics(), broker.config().maxOutbound());
        if (!broker.register(s)) {
            LOG.info("event=name_in_use name={} remote={}", hello.name(), ctx.channel().remoteAddress());
            closeWith(ctx, ErrorCode.NAME_IN_USE, "name " + hello.name() + " is in use", "hello");
            return;
        }
        session = s;
        helloTimeout.cancel(false);
        LOG.info("event=connect name={} user={} session={} remote={}", s.name(), principal.user(), s.sessionId(),
                ctx.channel().remoteAddress());
        s.send(new ServerFrame.Welcome(1, s.name(), s.sessionId(), SERVER, broker.config().maxFrame(),
                broker.config().idleTimeout().toMillis(), principal.user(), principal.permissions().roles()));
    }

    private void malformed(ChannelHandlerContext ctx, ProtocolException problem) {
        broker.metrics().protocolErrors.increment();
        if (session == null) {
            closeWith(ctx, problem.code(), problem.getMessage(), problem.ref().orElse(null));
            return;
        }
        if (++consecutiveErrors >= broker.config().maxErrors()) {
            LOG.warn("event=too_many_errors name={} last=\"{}\"", session.name(), problem.getMessage());
            closeWith(ctx, ErrorCode.TOO_MANY_ERRORS, consecutiveErrors + " bad frames in a row; last: "
                    + problem.getMessage(), problem.ref().orElse(null));
            return;
        }
        ctx.write(problem.toFrame(), ctx.voidPromise());
    }

    private void closeWith(ChannelHandlerContext ctx, String code, String message, String ref) {
        if (closing) {
            return;
        }
        closing = true;
        if (session != null) {
            session.closed();
        }
        ctx.writeAndFlush(Broker.error(code, message, ref)).addListener(ChannelFutureListener.CLOSE);
    }

    @Override
    public void channelReadComplete(ChannelHandlerContext ctx) {
        FlushBatch.flushAll();
        ctx.flush();
    }

    @Override
    public void channelWritabilityChanged(ChannelHandlerContext ctx) {
        if (session != null && ctx.channel().isWritable()) {
            session.onWritable();
        }
        ctx.fireChannelWritabilityChanged();
    }

    @Override
    public void userEventTriggered(ChannelHandlerContext ctx, Object evt) {
        if (evt instanceof IdleStateEvent) {
            LOG.info("event=idle_timeout name={}", session == null ? "-" : session.name());
            closeWith(ctx, ErrorCode.IDLE_TIMEOUT, "nothing received for "
                    + broker.config().idleTimeout().toMillis() + " ms", null);
        } else if (evt instanceof SslHandshakeCompletionEvent hs && !hs.isSuccess()) {
            LOG.info("event=tls_handshake_failed remote={} cause=\"{}\"", ctx.channel().remoteAddress(),
                    hs.cause().getMessage());
            ctx.close();
        }
        ctx.fireUserEventTriggered(evt);
    }

    @Override
    public void channelInactive(ChannelHandlerContext ctx) {
        broker.metrics().connections.decrementAndGet();
        if (helloTimeout != null) {
            helloTimeout.cancel(false);
        }
        if (session != null) {
            broker.remove(session);
            LOG.info("event=disconnect name={} session={}", session.name(), session.sessionId());
        }
        ctx.fireChannelInactive();
    }

    @Override
    public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
        if (cause instanceof FrameTooLargeException tooLarge) {
            broker.metrics().protocolErrors.increment();
            LOG.info("event=frame_too_large name={} length={}", session == null ? "-" : session.name(),
                    tooLarge.length());
            closeWith(ctx, ErrorCode.FRAME_TOO_LARGE, tooLarge.getMessage(), null);
        } else if (cause instanceof IOException || cause.getCause() instanceof IOException) {
            LOG.debug("event=io_error name={} cause=\"{}\"", session == null ? "-" : session.name(), cause.toString());
            ctx.close();
        } else {
            LOG.warn("event=handler_error name={}", session == null ? "-" : session.name(), cause);
            ctx.close();
        }
    }
}
