package org.robograph.jipc.broker.acl;

import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelHandler;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import org.robograph.jipc.protocol.ClientFrame;
import org.robograph.jipc.protocol.ErrorCode;
import org.robograph.jipc.protocol.ServerFrame;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.util.Optional;

/**
 * The access-control stage of the broker pipeline. Authenticates {@code hello} (a refusal answers
 * {@code error unauthorized} and closes), stores the {@link Principal} on the channel, and checks every
 * later frame with an {@link AccessRule}. A refused frame is dropped and handed to the
 * {@link RejectionHook}, which by default answers {@code error forbidden}; the connection stays open.
 */
@ChannelHandler.Sharable
public final class AclHandler extends ChannelInboundHandlerAdapter {
    private static final Logger LOG = LoggerFactory.getLogger(AclHandler.class);

    /** Called for every refused frame, after the refusal was answered. */
    @FunctionalInterface
    public interface RejectionHook {
        /** No-op hook. */
        RejectionHook NONE = (principal, frame, reason) -> { };

        void rejected(Optional<Principal> principal, ClientFrame frame, String reason);
    }

    private final Authenticator authenticator;
    private final AccessRule rule;
    private final RejectionHook hook;

    public AclHandler(Authenticator authenticator, AccessRule rule, RejectionHook hook) {
        this.authenticator = authenticator;
        this.rule = rule;
        this.hook = hook;
    }

    @Override
    public void channelRead(ChannelHandlerContext ctx, Object msg) {
        if (msg instanceof ClientFrame.Hello hello) {
            if (ctx.channel().attr(Principal.KEY).get() != null) {
                ctx.fireChannelRead(msg);
                return;
            }
            Optional<Principal> p = authenticator.authenticate(hello.name(), hello.token());
            if (p.isEmpty()) {
                String reason = "name '" + hello.name() + "' with this token is not admitted";
                LOG.warn("event=unauthorized name={} remote={}", hello.name(), ctx.channel().remoteAddress());
                hook.rejected(Optional.empty(), hello, reason);
                ctx.writeAndFlush(new ServerFrame.Error(ErrorCode.UNAUTHORIZED, reason, Optional.of("hello")))
                        .addListener(ChannelFutureListener.CLOSE);
                return;
            }
            ctx.channel().attr(Principal.KEY).set(p.get());
            ctx.fireChannelRead(msg);
            return;
        }
        Principal principal = ctx.channel().attr(Principal.KEY).get();
        if (principal != null && msg instanceof ClientFrame frame && !rule.permits(principal, frame)) {
            String reason = describe(frame) + " is not permitted for " + principal.name();
            LOG.info("event=forbidden name={} user={} what=\"{}\"", principal.name(), principal.user(), reason);
            hook.rejected(Optional.of(principal), frame, reason);
            ctx.write(new ServerFrame.Error(ErrorCode.FORBIDDEN, reason, Optional.of(ref(frame))));
            return;
        }
        ctx.fireChannelRead(msg);
    }

    private static String describe(ClientFrame f) {
        if (f instanceof ClientFrame.Pub p) {
            return "pub of type " + p.type() + p.to().map(t -> " to " + t).orElse("");
        } else if (f instanceof ClientFrame.Query q) {
            return "query of type " + q.type() + q.to().map(t -> " to " + t).orElse("");
        } else if (f instanceof ClientFrame.Sub s) {
            return "sub of type " + s.type();
        } else if (f instanceof ClientFrame.Define d) {
            return "define of type " + d.type();
        }
        return f.op();
    }

    private static String ref(ClientFrame f) {
        if (f instanceof ClientFrame.Pub p) {
            return p.mid().map(Object::toString).orElse("pub");
        } else if (f instanceof ClientFrame.Query q) {
            return q.qid().text();
        } else if (f instanceof ClientFrame.Sub s) {
            return s.sid();
        }
        return f.op();
    }
}
