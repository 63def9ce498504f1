package org.robograph.jipc.client;

import com.fasterxml.jackson.core.JsonProcessingException;
import io.netty.bootstrap.Bootstrap;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.PooledByteBufAllocator;
import io.netty.buffer.Unpooled;
import io.netty.channel.Channel;
import io.netty.channel.ChannelFuture;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.channel.ChannelInitializer;
import io.netty.channel.ChannelOption;
import io.netty.channel.EventLoopGroup;
import io.netty.channel.MultiThreadIoEventLoopGroup;
import io.netty.channel.WriteBufferWaterMark;
import io.netty.channel.nio.NioIoHandler;
import io.netty.channel.socket.SocketChannel;
import io.netty.channel.socket.nio.NioSocketChannel;
import io.netty.handler.ssl.SslContext;
import io.netty.handler.ssl.SslContextBuilder;
import io.netty.handler.ssl.SslHandler;
import io.netty.util.concurrent.DefaultThreadFactory;
import io.netty.util.concurrent.ScheduledFuture;
import io.netty.util.internal.PlatformDependent;
import org.robograph.jipc.protocol.ClientFrame;
import org.robograph.jipc.protocol.ErrorCode;
import org.robograph.jipc.protocol.Frame;
import org.robograph.jipc.protocol.FrameDecoder;
import org.robograph.jipc.protocol.FrameEncoder;
import org.robograph.jipc.protocol.FrameWriter;
import org.robograph.jipc.protocol.Id;
import org.robograph.jipc.protocol.Json;
import org.robograph.jipc.protocol.MalformedFrame;
import org.robograph.jipc.protocol.NamePattern;
import org.robograph.jipc.protocol.OpParser;
import org.robograph.jipc.protocol.RawJson;
import org.robograph.jipc.protocol.Schema;
import org.robograph.jipc.protocol.ServerFrame;
import org.robograph.jipc.protocol.TypePattern;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import javax.net.ssl.SSLException;
import javax.net.ssl.SSLParameters;
import java.io.File;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Queue;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executor;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.ThreadLocalRandom;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;

/**
 * A JIPC client: connects to a broker, defines types, publishes (fire-and-forget or acknowledged),
 * subscribes by type and sender pattern, queries and replies.
 *
 * <pre>{@code
 * JipcClient c = JipcClient.builder().address("127.0.0.1", 1381).name("r1/dispatch").token(t).build();
 * c.connect().get(5, SECONDS);
 * c.subscribe("Run_Petri_Net", m -> start(m.data()));
 * c.publishAcked(Publication.to("r1/navigator", "Goto", Map.of("x", 1.0))).thenAccept(n -> ...);
 * }</pre>
 *
 * <p>Handlers, listeners and future completions run on the client's handler executor (one thread per
 * client unless another executor is given), never on the I/O thread, one at a time and in arrival order.
 * After a lost connection the client reconnects with exponential back-off and jitter, says hello again,
 * re-defines, re-subscribes and re-sends acknowledged publishes that were not acknowledged. Publishes
 * made meanwhile wait in a bounded outbox; when it is full they fail with {@link OutboxFullException}.
 * Duplicates (same sender and {@code mid}) are dropped before they reach a handler.
 */
public final class JipcClient implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(JipcClient.class);
    private static volatile EventLoopGroup sharedGroup;

    private final String host;
    private final int port;
    private final String name;
    private final Optional<String> token;
    private final SslContext ssl;
    private final EventLoopGroup group;
    private final Executor handlerExecutor;
    private final ExecutorService ownExecutor;
    private final Duration minBackoff;
    private final Duration maxBackoff;
    private final Duration sendTimeout;
    private final int dedupPerSender;

    private final String midPrefix = Long.toString(ThreadLocalRandom.current().nextLong() >>> 1, 36) + "-";
    private final AtomicLong counter = new AtomicLong();
    private final Object lock = new Object();
    private final Map<String, ClientFrame.Define> definitions = new LinkedHashMap<>();
    private final Map<String, LocalSub> subscriptions = new ConcurrentHashMap<>();
    private final Map<String, PendingAck> unacked = new LinkedHashMap<>();
    private final Map<String, CompletableFuture<Reply>> queries = new ConcurrentHashMap<>();
    private final Map<String, CompletableFuture<List<ServerFrame.CatalogEntry>>> catalogs = new ConcurrentHashMap<>();
    private final List<ConnectionStateListener> stateListeners = new CopyOnWriteArrayList<>();
    private final List<Consumer<JipcException>> errorListeners = new CopyOnWriteArrayList<>();
    private final Queue<Object> outgoing = PlatformDependent.newMpscQueue();
    private final AtomicInteger queued = new AtomicInteger();
    private final Object space = new Object();
    private volatile boolean waitingForSpace;
    private final int outboxSize;
    private final AtomicBoolean drainScheduled = new AtomicBoolean();
    private final SerialInbox inbox;
    private final Dedup dedup;
    private final CompletableFuture<Void> firstConnect = new CompletableFuture<>();

    private volatile Channel active;
    private volatile ConnectionState state = ConnectionState.DISCONNECTED;
    private volatile boolean closed;
    private volatile boolean started;
    private boolean everConnected;
    private int attempt;

    private record LocalSub(String sid, TypePattern type, Optional<NamePattern> from, boolean self,
                            MessageHandler handler) {
        boolean accepts(Message m, String me) {
            return type.matches(m.type()) && (self || !me.equals(m.from()))
                    && (from.isEmpty() || from.get().matches(m.from()));
        }

        ClientFrame.Sub frame() {
            return new ClientFrame.Sub(sid, type, from, self);
        }
    }

    private record PendingAck(byte[] frame, CompletableFuture<Integer> future) {
    }

    private JipcClient(Builder b) {
        this.host = b.host;
        this.port = b.port;
        this.name = b.name;
        this.token = Optional.ofNullable(b.token);
        this.ssl = b.ssl;
        this.group = b.group != null ? b.group : shared();
        if (b.executor != null) {
            this.handlerExecutor = b.executor;
            this.ownExecutor = null;
        } else {
            this.ownExecutor = Executors.newSingleThreadExecutor(new DefaultThreadFactory("jipc-client-"
                    + name.replace('/', '-'), true));
            this.handlerExecutor = ownExecutor;
        }
        this.minBackoff = b.minBackoff;
        this.maxBackoff = b.maxBackoff;
        this.sendTimeout = b.sendTimeout;
        this.outboxSize = b.outbox;
        this.dedupPerSender = b.dedupPerSender;
        this.inbox = new SerialInbox(handlerExecutor);
        this.dedup = new Dedup(dedupPerSender);
    }

    private static EventLoopGroup shared() {
        EventLoopGroup g = sharedGroup;
        if (g == null) {
            synchronized (JipcClient.class) {
                g = sharedGroup;
                if (g == null) {
                    g = new MultiThreadIoEventLoopGroup(Math.min(2, Runtime.getRuntime().availableProcessors()),
                            new DefaultThreadFactory("jipc-client-io", true), NioIoHandler.newFactory());
                    sharedGroup = g;
                }
            }
        }
        return g;
    }

    public static Builder builder() {
        return new Builder();
    }

    /** The name this client connects as. */
    public String name() {
        return name;
    }

    public ConnectionState state() {
        return state;
    }

    /**
     * Starts connecting (and reconnecting until {@link #close()}). The future completes on the first
     * {@code welcome}, or fails when the broker refuses this client (unauthorized, name in use, version).
     */
    public CompletableFuture<Void> connect() {
        synchronized (lock) {
            if (closed) {
                throw new JipcException(JipcException.CLOSED, "client is closed", null);
            }
            if (!started) {
                started = true;
                attemptConnect();
            }
        }
        return firstConnect;
    }

    /** Declares a message type (also re-sent after every reconnection). {@code schema} may be null. */
    public void define(String type, Map<String, ?> schema, boolean latest, String doc) {
        Optional<RawJson> json = Optional.empty();
        Optional<Schema> parsed = Optional.empty();
        if (schema != null) {
            try {
                json = Optional.of(RawJson.wrap(Json.MAPPER.writeValueAsBytes(schema)));
                parsed = Optional.of(Schema.fromJson(Json.MAPPER.readTree(json.get().bytes()), type));
            } catch (Exception e) {
                throw new IllegalArgumentException("invalid schema for " + type + ": " + e.getMessage(), e);
            }
        }
        ClientFrame.Define d = new ClientFrame.Define(type, json, parsed, latest, doc == null ? "" : doc);
        synchronized (lock) {
            definitions.put(type, d);
        }
        send(d, false);
    }

    /** Publishes fire-and-forget, unaddressed. */
    public void publish(String type, Map<String, ?> data) {
        publish(Publication.of(type, data));
    }

    /** Publishes fire-and-forget. */
    public void publish(Publication p) {
        send(new ClientFrame.Pub(p.type(), data(p.data()), to(p.to()), Optional.empty(), false), true);
    }

    /**
     * Publishes fire-and-forget with {@code data} already written as JSON text (one object), e.g. when
     * forwarding. {@code to} may be null.
     */
    public void publishJson(String type, String to, String jsonObject) {
        String trimmed = jsonObject.strip();
        if (!trimmed.startsWith("{") || !trimmed.endsWith("}")) {
            throw new IllegalArgumentException("data must be one JSON object");
        }
        send(new ClientFrame.Pub(type, RawJson.of(trimmed), to(Optional.ofNullable(to)), Optional.empty(),
                false), true);
    }

    /** Publishes with acknowledgement, unaddressed: the future gives the number of receivers. */
    public CompletableFuture<Integer> publishAcked(String type, Map<String, ?> data) {
        return publishAcked(Publication.of(type, data));
    }

    /**
     * Publishes with acknowledgement. The future gives the number of receivers, or fails with a
     * {@link JipcException} ({@code no_receiver} when addressed to no one, {@code forbidden},
     * {@code invalid_data}). Not acknowledged before a disconnection, it is sent again after reconnecting.
     */
    public CompletableFuture<Integer> publishAcked(Publication p) {
        String mid = midPrefix + counter.incrementAndGet();
        ClientFrame.Pub pub = new ClientFrame.Pub(p.type(), data(p.data()), to(p.to()), Optional.of(Id.of(mid)), true);
        ByteBuf buf = Unpooled.buffer(pub.data().length() + 128);
        FrameWriter.write(pub, buf);
        byte[] copy = new byte[buf.readableBytes()];
        buf.getBytes(buf.readerIndex(), copy);
        buf.release();
        CompletableFuture<Integer> f = new CompletableFuture<>();
        synchronized (lock) {
            unacked.put(mid, new PendingAck(copy, f));
        }
        try {
            send(pub, true);
        } catch (RuntimeException e) {
            synchronized (lock) {
                unacked.remove(mid);
            }
            throw e;
        }
        return f;
    }

    /** Subscribes to a type (or pattern {@code Foo*}, {@code *}) from anyone but this client. */
    public Subscription subscribe(String typePattern, MessageHandler handler) {
        return subscribe(typePattern, null, false, handler);
    }

    /** Subscribes to a type (pattern) from senders matching {@code fromPattern} (null for anyone). */
    public Subscription subscribe(String typePattern, String fromPattern, MessageHandler handler) {
        return subscribe(typePattern, fromPattern, false, handler);
    }

    /** Subscribes; with {@code self} this client also gets its own messages. */
    public Subscription subscribe(String typePattern, String fromPattern, boolean self, MessageHandler handler) {
        Objects.requireNonNull(handler, "handler");
        String sid = "s" + counter.incrementAndGet();
        LocalSub sub = new LocalSub(sid, TypePattern.parse(typePattern),
                fromPattern == null ? Optional.empty() : Optional.of(NamePattern.parse(fromPattern)), self, handler);
        subscriptions.put(sid, sub);
        send(sub.frame(), false);
        return new Subscription() {
            private final AtomicBoolean done = new AtomicBoolean();

            @Override
            public String sid() {
                return sid;
            }

            @Override
            public void close() {
                if (done.compareAndSet(false, true) && subscriptions.remove(sid) != null && !closed) {
                    send(new ClientFrame.Unsub(sid), false);
                }
            }
        };
    }

    /** Answers queries of a type (pattern) with {@code handler}; a handler failure replies {@code {"error": ...}}. */
    public Subscription onQuery(String typePattern, QueryHandler handler) {
        return subscribe(typePattern, null, false, m -> {
            if (!m.isQuery()) {
                return;
            }
            Map<String, ?> answer;
            try {
                answer = handler.answer(m);
            } catch (Exception e) {
                answer = Map.of("error", String.valueOf(e.getMessage()));
            }
            reply(m, answer == null ? Map.of() : answer);
        });
    }

    /** Sends the reply to a received query. */
    public void reply(Message query, Map<String, ?> data) {
        String qid = query.qid().orElseThrow(() -> new IllegalArgumentException("not a query: " + query));
        Id id = query.frame().qid().orElseThrow();
        Objects.requireNonNull(qid);
        send(new ClientFrame.Reply(id, query.from(), data(data)), true);
    }

    /**
     * Sends a query to the subscribers of {@code type} (only those named by {@code to}, if not null) and
     * completes with the first reply; fails with {@code no_receiver}, a {@link TimeoutException} after
     * {@code timeout}, or {@code disconnected}.
     */
    public CompletableFuture<Reply> query(String type, Map<String, ?> data, String to, Duration timeout) {
        String qid = "q" + midPrefix + counter.incrementAndGet();
        CompletableFuture<Reply> f = new CompletableFuture<>();
        queries.put(qid, f);
        f.orTimeout(timeout.toMillis(), TimeUnit.MILLISECONDS).whenComplete((r, e) -> queries.remove(qid));
        try {
            send(new ClientFrame.Query(type, data(data), to(Optional.ofNullable(to)), Id.of(qid)), true);
        } catch (RuntimeException e) {
            queries.remove(qid);
            throw e;
        }
        return f;
    }

    /** The broker's message catalog. */
    public CompletableFuture<List<ServerFrame.CatalogEntry>> catalog() {
        String qid = "c" + midPrefix + counter.incrementAndGet();
        CompletableFuture<List<ServerFrame.CatalogEntry>> f = new CompletableFuture<>();
        catalogs.put(qid, f);
        f.orTimeout(30, TimeUnit.SECONDS).whenComplete((r, e) -> catalogs.remove(qid));
        send(new ClientFrame.Catalog(Id.of(qid)), false);
        return f;
    }

    /** The broker's metrics snapshot (the {@code $SYS/metrics} query). */
    public CompletableFuture<Map<String, Object>> brokerMetrics(Duration timeout) {
        return query("$SYS/metrics", Map.of(), null, timeout).thenApply(Reply::data);
    }

    public void addStateListener(ConnectionStateListener listener) {
        stateListeners.add(listener);
    }

    /** Errors from the broker that answer no pending future (a refused subscription or define). */
    public void onError(Consumer<JipcException> listener) {
        errorListeners.add(listener);
    }

    /** Frames waiting to be written (in the outbox while disconnected). */
    public int pendingFrames() {
        return queued.get();
    }

    /** Stops reconnecting, fails pending futures with {@code closed} and closes the connection. */
    @Override
    public void close() {
        Channel ch;
        synchronized (lock) {
            if (closed) {
                return;
            }
            closed = true;
            ch = active;
            active = null;
        }
        if (ch != null) {
            ch.flush();
            ch.close().awaitUninterruptibly(2, TimeUnit.SECONDS);
        }
        JipcException ex = new JipcException(JipcException.CLOSED, "client closed", null);
        failPending(ex, true);
        outgoing.clear();
        setState(ConnectionState.CLOSED, null);
        firstConnect.completeExceptionally(ex);
        if (ownExecutor != null) {
            ownExecutor.execute(ownExecutor::shutdown);
        }
    }

    // ---- sending

    private static RawJson data(Map<String, ?> data) {
        try {
            return RawJson.wrap(Json.MAPPER.writeValueAsBytes(data));
        } catch (JsonProcessingException e) {
            throw new IllegalArgumentException("data cannot be written as JSON: " + e.getOriginalMessage(), e);
        }
    }

    private static Optional<NamePattern> to(Optional<String> to) {
        return to.map(NamePattern::parse);
    }

    /** Queues a frame; it is encoded by the I/O thread (pooled buffers there are cheapest). */
    private void send(Frame frame, boolean mayBlock) {
        if (closed) {
            throw new JipcException(JipcException.CLOSED, "client is closed", null);
        }
        while (queued.incrementAndGet() > outboxSize) {
            queued.decrementAndGet();
            if (!mayBlock || active == null || !awaitSpace()) {
                throw new OutboxFullException(outboxSize + " frames already wait to be sent"
                        + (active == null ? " while disconnected from " + host + ":" + port : ""));
            }
        }
        outgoing.offer(frame);
        Channel ch = active;
        if (ch != null) {
            scheduleDrain(ch);
        }
    }

    /** Blocks until the outbox is half empty (not one frame at a time: that would ping-pong threads). */
    private boolean awaitSpace() {
        long deadline = System.nanoTime() + sendTimeout.toNanos();
        synchronized (space) {
            waitingForSpace = true;
            try {
                while (queued.get() > outboxSize / 2) {
                    long left = deadline - System.nanoTime();
                    if (left <= 0 || active == null || closed) {
                        return false;
                    }
                    space.wait(Math.max(1, left / 1_000_000));
                }
                return true;
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return false;
            } finally {
                waitingForSpace = false;
            }
        }
    }

    private void wakeWriters() {
        if (waitingForSpace) {
            synchronized (space) {
                space.notifyAll();
            }
        }
    }

    private void scheduleDrain(Channel ch) {
        if (!drainScheduled.getAndSet(true)) {
            ch.eventLoop().execute(() -> drain(ch));
        }
    }

    private void drain(Channel ch) {
        drainScheduled.set(false);
        if (ch != active) {
            return;
        }
        Object b;
        int wrote = 0;
        while (ch.isWritable() && (b = outgoing.poll()) != null) {
            ch.write(b, ch.voidPromise());
            wrote++;
        }
        if (wrote > 0) {
            ch.flush();
            if (queued.addAndGet(-wrote) <= outboxSize / 2) {
                wakeWriters();
            }
        }
    }

    // ---- connecting

    private void attemptConnect() {
        if (closed) {
            return;
        }
        setState(ConnectionState.CONNECTING, null);
        Bootstrap b = new Bootstrap().group(group).channel(NioSocketChannel.class)
                .option(ChannelOption.TCP_NODELAY, true)
                .option(ChannelOption.CONNECT_TIMEOUT_MILLIS, 5000)
                .option(ChannelOption.ALLOCATOR, PooledByteBufAllocator.DEFAULT)
                .option(ChannelOption.WRITE_BUFFER_WATER_MARK, new WriteBufferWaterMark(256 << 10, 1 << 20))
                .handler(new ChannelInitializer<SocketChannel>() {
                    @Override
                    protected void initChannel(SocketChannel ch) {
                        if (ssl != null) {
                            SslHandler h = ssl.newHandler(ch.alloc(), host, port);
                            SSLParameters params = h.engine().getSSLParameters();
                            params.setEndpointIdentificationAlgorithm("HTTPS");
                            h.engine().setSSLParameters(params);
                            ch.pipeline().addLast("tls", h);
                        }
                        ch.pipeline().addLast("frames", new FrameDecoder(64 << 20, OpParser.SERVER_FRAMES));
                        ch.pipeline().addLast("encoder", FrameEncoder.INSTANCE);
                        ch.pipeline().addLast("client", new Handler());
                    }
                });
        ChannelFuture cf = b.connect(host, port);
        cf.addListener(f -> {
            if (!f.isSuccess()) {
                scheduleReconnect(f.cause());
            }
        });
    }

    private void scheduleReconnect(Throwable cause) {
        long delay;
        synchronized (lock) {
            if (closed) {
                return;
            }
            long base = Math.min(maxBackoff.toMillis(), minBackoff.toMillis() << Math.min(attempt, 20));
            attempt++;
            delay = base / 2 + ThreadLocalRandom.current().nextLong(base / 2 + 1);
        }
        setState(ConnectionState.DISCONNECTED, cause);
        LOG.debug("event=reconnect name={} inMs={} cause=\"{}\"", name, delay, cause == null ? "-" : cause.toString());
        group.next().schedule(this::attemptConnect, delay, TimeUnit.MILLISECONDS);
    }

    private void setState(ConnectionState s, Throwable cause) {
        if (state == s && s != ConnectionState.DISCONNECTED) {
            return;
        }
        state = s;
        Optional<Throwable> c = Optional.ofNullable(cause);
        for (ConnectionStateListener l : stateListeners) {
            inbox.submit(() -> l.stateChanged(s, c));
        }
    }

    private void failPending(JipcException ex, boolean includeAcked) {
        for (CompletableFuture<Reply> q : queries.values()) {
            inbox.submit(() -> q.completeExceptionally(ex));
        }
        for (CompletableFuture<List<ServerFrame.CatalogEntry>> c : catalogs.values()) {
            inbox.submit(() -> c.completeExceptionally(ex));
        }
        if (includeAcked) {
            List<PendingAck> acks;
            synchronized (lock) {
                acks = new ArrayList<>(unacked.values());
                unacked.clear();
            }
            for (PendingAck a : acks) {
                inbox.submit(() -> a.future().completeExceptionally(ex));
            }
        }
    }

    /** The connection's handler: handshake, then dispatching what the broker sends. */
    private final class Handler extends ChannelInboundHandlerAdapter {
        private boolean welcomed;
        private ScheduledFuture<?> pinger;

        @Override
        public void channelActive(ChannelHandlerContext ctx) {
            ctx.writeAndFlush(new ClientFrame.Hello(1, name, token));
            ctx.fireChannelActive();
        }

        @Override
        public void channelRead(ChannelHandlerContext ctx, Object msg) {
            if (msg instanceof ServerFrame.Msg m) {
                onMsg(new Message(m));
            } else if (msg instanceof ServerFrame.Ack a) {
                PendingAck p;
                synchronized (lock) {
                    p = unacked.remove(a.mid().text());
                }
                if (p != null) {
                    inbox.submit(() -> p.future().complete(a.delivered()));
                }
            } else if (msg instanceof ServerFrame.Reply r) {
                CompletableFuture<Reply> f = queries.remove(r.qid().text());
                if (f != null) {
                    inbox.submit(() -> {
                        try {
                            f.complete(new Reply(r.from(), new Message(new ServerFrame.Msg("", r.from(),
                                    Optional.empty(), 0, 0, r.data(), Optional.empty(), Optional.empty())).data()));
                        } catch (RuntimeException e) {
                            f.completeExceptionally(e);
                        }
                    });
                }
            } else if (msg instanceof ServerFrame.Welcome w) {
                welcome(ctx, w);
            } else if (msg instanceof ServerFrame.Catalog c) {
                CompletableFuture<List<ServerFrame.CatalogEntry>> f = catalogs.remove(c.qid().text());
                if (f != null) {
                    inbox.submit(() -> f.complete(c.types()));
                }
            } else if (msg instanceof ServerFrame.Error e) {
                onError(ctx, e);
            } else if (msg instanceof MalformedFrame bad) {
                LOG.warn("event=bad_frame_from_broker name={} problem=\"{}\"", name, bad.problem().getMessage());
            }
        }

        private void welcome(ChannelHandlerContext ctx, ServerFrame.Welcome w) {
            welcomed = true;
            Channel ch = ctx.channel();
            List<ClientFrame> replay = new ArrayList<>();
            List<byte[]> resend = new ArrayList<>();
            synchronized (lock) {
                if (closed) {
                    ch.close();
                    return;
                }
                replay.addAll(definitions.values());
                for (LocalSub s : subscriptions.values()) {
                    replay.add(s.frame());
                }
                for (PendingAck p : unacked.values()) {
                    resend.add(p.frame());
                }
                attempt = 0;
                active = ch;
            }
            boolean reconnect = everConnected;
            everConnected = true;
            if (reconnect) {
                for (ClientFrame f : replay) {
                    ch.write(f, ch.voidPromise());
                }
                for (byte[] b : resend) {
                    ch.write(Unpooled.wrappedBuffer(b), ch.voidPromise());
                }
                ch.flush();
                LOG.info("event=reconnected name={} session={} resent={}", name, w.session(), resend.size());
            }
            long ping = w.idleTimeoutMs() / 3;
            if (ping > 0) {
                pinger = ch.eventLoop().scheduleAtFixedRate(
                        () -> ch.writeAndFlush(new ClientFrame.Ping(RawJson.of(Long.toString(System.nanoTime())))),
                        ping, ping, TimeUnit.MILLISECONDS);
            }
            setState(ConnectionState.CONNECTED, null);
            inbox.submit(() -> firstConnect.complete(null));
            scheduleDrain(ch);
        }

        private void onError(ChannelHandlerContext ctx, ServerFrame.Error e) {
            String ref = e.ref().orElse(null);
            JipcException ex = new JipcException(e.code(), e.message(), ref);
            if (!welcomed) {
                boolean fatal = !ErrorCode.NAME_IN_USE.equals(e.code()) || !everConnected;
                LOG.warn("event=refused name={} code={} message=\"{}\"", name, e.code(), e.message());
                if (fatal) {
                    synchronized (lock) {
                        closed = true;
                    }
                    // state first: whoever wakes on the failed connect must see CLOSED
                    setState(ConnectionState.CLOSED, ex);
                    inbox.submit(() -> firstConnect.completeExceptionally(ex));
                    failPending(ex, true);
                }
                return;
            }
            if (ref != null) {
                PendingAck p;
                synchronized (lock) {
                    p = unacked.remove(ref);
                }
                if (p != null) {
                    inbox.submit(() -> p.future().completeExceptionally(ex));
                    return;
                }
                CompletableFuture<Reply> q = queries.remove(ref);
                if (q != null) {
                    inbox.submit(() -> q.completeExceptionally(ex));
                    return;
                }
                CompletableFuture<List<ServerFrame.CatalogEntry>> c = catalogs.remove(ref);
                if (c != null) {
                    inbox.submit(() -> c.completeExceptionally(ex));
                    return;
                }
            }
            if (ErrorCode.SHUTDOWN.equals(e.code()) || ErrorCode.SLOW_CONSUMER.equals(e.code())) {
                LOG.info("event=broker_closing name={} code={}", name, e.code());
            }
            for (Consumer<JipcException> l : errorListeners) {
                inbox.submit(() -> l.accept(ex));
            }
            if (errorListeners.isEmpty()) {
                LOG.warn("event=broker_error name={} code={} message=\"{}\" ref={}", name, e.code(), e.message(), ref);
            }
        }

        private void onMsg(Message m) {
            List<MessageHandler> handlers = null;
            for (LocalSub s : subscriptions.values()) {
                if (s.accepts(m, name)) {
                    if (handlers == null) {
                        handlers = new ArrayList<>(2);
                    }
                    handlers.add(s.handler());
                }
            }
            if (handlers == null) {
                return;
            }
            List<MessageHandler> hs = handlers;
            inbox.submit(() -> {
                if (m.mid().isPresent() && dedup.seen(m.from(), m.mid().get())) {
                    return;
                }
                for (MessageHandler h : hs) {
                    try {
                        h.onMessage(m);
                    } catch (Exception e) {
                        LOG.warn("event=handler_failed name={} type={}", name, m.type(), e);
                    }
                }
            });
        }

        @Override
        public void channelWritabilityChanged(ChannelHandlerContext ctx) {
            if (ctx.channel().isWritable() && ctx.channel() == active) {
                scheduleDrain(ctx.channel());
            }
            ctx.fireChannelWritabilityChanged();
        }

        @Override
        public void channelInactive(ChannelHandlerContext ctx) {
            if (pinger != null) {
                pinger.cancel(false);
            }
            boolean wasActive;
            synchronized (lock) {
                wasActive = active == ctx.channel();
                if (wasActive) {
                    active = null;
                }
            }
            if (wasActive) {
                wakeWriters();
                LOG.info("event=disconnected name={}", name);
                failPending(new JipcException(JipcException.DISCONNECTED, "connection to " + host + ":" + port
                        + " lost", null), false);
            }
            if (!closed) {
                scheduleReconnect(null);
            }
        }

        @Override
        public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
            LOG.debug("event=connection_error name={} cause=\"{}\"", name, cause.toString());
            ctx.close();
        }
    }

    /** Runs tasks one at a time on an executor, in submission order, without one task per hop to the executor. */
    private static final class SerialInbox implements Runnable {
        private final Executor executor;
        private final Queue<Runnable> tasks = PlatformDependent.newMpscQueue();
        private final AtomicBoolean scheduled = new AtomicBoolean();

        SerialInbox(Executor executor) {
            this.executor = executor;
        }

        void submit(Runnable r) {
            tasks.offer(r);
            if (!scheduled.getAndSet(true)) {
                try {
                    executor.execute(this);
                } catch (java.util.concurrent.RejectedExecutionException e) {
                    scheduled.set(false);
                }
            }
        }

        @Override
        public void run() {
            int n = 0;
            Runnable r;
            while ((r = tasks.poll()) != null) {
                try {
                    r.run();
                } catch (RuntimeException e) {
                    LOG.warn("event=callback_failed", e);
                }
                if (++n == 8192) {
                    break;
                }
            }
            scheduled.set(false);
            if (!tasks.isEmpty() && !scheduled.getAndSet(true)) {
                executor.execute(this);
            }
        }
    }

    /** Recent {@code mid}s per sender; touched only from the serial inbox. */
    private static final class Dedup {
        private final int perSender;
        private final Map<String, LinkedHashMap<String, Boolean>> bySender = new LinkedHashMap<>(16, 0.75f, true) {
            @Override
            protected boolean removeEldestEntry(Map.Entry<String, LinkedHashMap<String, Boolean>> e) {
                return size() > 1024;
            }
        };

        Dedup(int perSender) {
            this.perSender = perSender;
        }

        boolean seen(String sender, String mid) {
            LinkedHashMap<String, Boolean> w = bySender.computeIfAbsent(sender, s -> new LinkedHashMap<>(64, 0.75f,
                    false) {
                @Override
                protected boolean removeEldestEntry(Map.Entry<String, Boolean> e) {
                    return size() > perSender;
                }
            });
            return w.put(mid, Boolean.TRUE) != null;
        }
    }

    /** Builds a {@link JipcClient}; {@link #name(String)} is required. */
    public static final class Builder {
        private String host = "127.0.0.1";
        private int port = 1381;
        private String name;
        private String token;
        private SslContext ssl;
        private EventLoopGroup group;
        private Executor executor;
        private Duration minBackoff = Duration.ofMillis(100);
        private Duration maxBackoff = Duration.ofSeconds(5);
        private Duration sendTimeout = Duration.ofSeconds(30);
        private int outbox = 65_536;
        private int dedupPerSender = 8192;

        public Builder address(String host, int port) {
            this.host = host;
            this.port = port;
            return this;
        }

        public Builder name(String name) {
            this.name = name;
            return this;
        }

        public Builder token(String token) {
            this.token = token;
            return this;
        }

        /** TLS with a ready Netty client context. */
        public Builder tls(SslContext context) {
            this.ssl = context;
            return this;
        }

        /** TLS trusting the CA certificates of a PEM file. */
        public Builder tls(File trustedCaPem) throws SSLException {
            return tls(SslContextBuilder.forClient().trustManager(trustedCaPem).build());
        }

        /** TLS trusting a CA PEM file and presenting a client certificate with its PKCS#8 PEM key. */
        public Builder tls(File trustedCaPem, File clientCertPem, File clientKeyPem) throws SSLException {
            return tls(SslContextBuilder.forClient().trustManager(trustedCaPem)
                    .keyManager(clientCertPem, clientKeyPem).build());
        }

        /** Netty threads to use instead of the shared client threads. */
        public Builder eventLoopGroup(EventLoopGroup group) {
            this.group = group;
            return this;
        }

        /** Where handlers, listeners and futures run (a single thread of its own by default). */
        public Builder handlerExecutor(Executor executor) {
            this.executor = executor;
            return this;
        }

        /** Reconnection back-off: from {@code min}, doubling, up to {@code max}, each with random jitter. */
        public Builder backoff(Duration min, Duration max) {
            this.minBackoff = min;
            this.maxBackoff = max;
            return this;
        }

        /** Frames that may wait to be written; publishing beyond fails with {@link OutboxFullException}. */
        public Builder outboxCapacity(int frames) {
            this.outbox = frames;
            return this;
        }

        /** How long a publish may block while connected and the outbox is full, before it fails. */
        public Builder sendTimeout(Duration timeout) {
            this.sendTimeout = timeout;
            return this;
        }

        public JipcClient build() {
            if (name == null || !org.robograph.jipc.protocol.Names.isValidName(name)) {
                throw new IllegalArgumentException("a valid client name is required, got " + name);
            }
            if (minBackoff.isNegative() || minBackoff.isZero() || maxBackoff.compareTo(minBackoff) < 0) {
                throw new IllegalArgumentException("need 0 < min back-off <= max back-off");
            }
            return new JipcClient(this);
        }
    }
}
