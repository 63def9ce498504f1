package org.robograph.jipc.web;

import io.netty.buffer.Unpooled;
import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.SimpleChannelInboundHandler;
import io.netty.handler.codec.http.DefaultFullHttpResponse;
import io.netty.handler.codec.http.FullHttpRequest;
import io.netty.handler.codec.http.FullHttpResponse;
import io.netty.handler.codec.http.HttpHeaderNames;
import io.netty.handler.codec.http.HttpHeaderValues;
import io.netty.handler.codec.http.HttpHeaders;
import io.netty.handler.codec.http.HttpMethod;
import io.netty.handler.codec.http.HttpResponseStatus;
import io.netty.handler.codec.http.HttpUtil;
import io.netty.handler.codec.http.HttpVersion;
import io.netty.handler.codec.http.QueryStringDecoder;
import io.netty.handler.timeout.IdleStateEvent;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.Optional;

/**
 * Plain HTTP on the gateway: {@code GET}/{@code HEAD} of the page's files, {@code /world.json} and
 * {@code /nets/...}, every response with the security headers; {@code /ws} is passed on to the WebSocket
 * handshake only when its {@code Origin} is the gateway's own or allow-listed (a request without
 * {@code Origin} comes from a non-browser client and is let through: the token still guards it). Paths are
 * logged without their query string.
 */
final class WebRequestHandler extends SimpleChannelInboundHandler<FullHttpRequest> {
    private static final Logger LOG = LoggerFactory.getLogger(WebRequestHandler.class);
    static final String CSP = "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; "
            + "connect-src 'self'; base-uri 'none'; form-action 'none'; frame-ancestors 'none'";

    private final WebContent content;
    private final List<String> allowedOrigins;
    private final String scheme;

    WebRequestHandler(WebContent content, List<String> allowedOrigins, boolean tls) {
        super(false);
        this.content = content;
        this.allowedOrigins = allowedOrigins;
        this.scheme = tls ? "https" : "http";
    }

    @Override
    protected void channelRead0(ChannelHandlerContext ctx, FullHttpRequest req) throws Exception {
        String path = new QueryStringDecoder(req.uri()).path();
        if (!req.decoderResult().isSuccess()) {
            req.release();
            respond(ctx, req, HttpResponseStatus.BAD_REQUEST, "bad request\n");
            return;
        }
        if (path.equals("/ws")) {
            String origin = req.headers().get(HttpHeaderNames.ORIGIN);
            if (origin != null && !originAllowed(origin, req.headers().get(HttpHeaderNames.HOST))) {
                LOG.warn("event=web_origin_refused origin=\"{}\" remote={}", printable(origin),
                        ctx.channel().remoteAddress());
                req.release();
                respond(ctx, req, HttpResponseStatus.FORBIDDEN, "origin not allowed\n");
                return;
            }
            ctx.fireChannelRead(req);
            return;
        }
        try {
            if (!req.method().equals(HttpMethod.GET) && !req.method().equals(HttpMethod.HEAD)) {
                FullHttpResponse r = response(HttpResponseStatus.METHOD_NOT_ALLOWED, "GET or HEAD only\n",
                        "text/plain; charset=utf-8");
                r.headers().set(HttpHeaderNames.ALLOW, "GET, HEAD");
                send(ctx, req, r);
                return;
            }
            Optional<WebContent.Resource> res = content.find(path);
            if (res.isEmpty()) {
                LOG.debug("event=web_not_found path=\"{}\"", printable(path));
                respond(ctx, req, HttpResponseStatus.NOT_FOUND, "not found\n");
                return;
            }
            FullHttpResponse r = new DefaultFullHttpResponse(HttpVersion.HTTP_1_1, HttpResponseStatus.OK,
                    req.method().equals(HttpMethod.HEAD) ? Unpooled.EMPTY_BUFFER
                            : Unpooled.wrappedBuffer(res.get().bytes()));
            r.headers().set(HttpHeaderNames.CONTENT_TYPE, res.get().contentType());
            HttpUtil.setContentLength(r, res.get().bytes().length);
            send(ctx, req, r);
        } finally {
            req.release();
        }
    }

    private boolean originAllowed(String origin, String host) {
        if (host != null && origin.equalsIgnoreCase(scheme + "://" + host)) {
            return true;
        }
        return allowedOrigins.stream().anyMatch(o -> o.equalsIgnoreCase(origin));
    }

    private void respond(ChannelHandlerContext ctx, FullHttpRequest req, HttpResponseStatus status, String text) {
        send(ctx, req, response(status, text, "text/plain; charset=utf-8"));
    }

    private static FullHttpResponse response(HttpResponseStatus status, String text, String type) {
        byte[] b = text.getBytes(StandardCharsets.UTF_8);
        FullHttpResponse r = new DefaultFullHttpResponse(HttpVersion.HTTP_1_1, status, Unpooled.wrappedBuffer(b));
        r.headers().set(HttpHeaderNames.CONTENT_TYPE, type);
        HttpUtil.setContentLength(r, b.length);
        return r;
    }

    private static void send(ChannelHandlerContext ctx, FullHttpRequest req, FullHttpResponse r) {
        securityHeaders(r.headers());
        boolean keepAlive = HttpUtil.isKeepAlive(req) && r.status().code() < 400;
        if (keepAlive) {
            r.headers().set(HttpHeaderNames.CONNECTION, HttpHeaderValues.KEEP_ALIVE);
            ctx.writeAndFlush(r);
        } else {
            r.headers().set(HttpHeaderNames.CONNECTION, HttpHeaderValues.CLOSE);
            ctx.writeAndFlush(r).addListener(ChannelFutureListener.CLOSE);
        }
    }

    /** The headers of every HTTP response of the gateway. */
    static void securityHeaders(HttpHeaders h) {
        h.set("Content-Security-Policy", CSP);
        h.set("X-Content-Type-Options", "nosniff");
        h.set("X-Frame-Options", "DENY");
        h.set("Referrer-Policy", "no-referrer");
        h.set("Cross-Origin-Opener-Policy", "same-origin");
        h.set("Cross-Origin-Resource-Policy", "same-origin");
        h.set(HttpHeaderNames.CACHE_CONTROL, "no-store");
    }

    private static String printable(String s) {
        String t = s.length() > 200 ? s.substring(0, 200) : s;
        return t.replaceAll("[^\\x20-\\x7e]", "?").replace("\"", "'");
    }

    @Override
    public void userEventTriggered(ChannelHandlerContext ctx, Object evt) {
        if (evt instanceof IdleStateEvent) {
            ctx.close();
            return;
        }
        ctx.fireUserEventTriggered(evt);
    }

    @Override
    public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
        LOG.debug("event=web_error remote={} cause=\"{}\"", ctx.channel().remoteAddress(), cause.toString());
        ctx.close();
    }
}
