package org.robograph.jipc.broker;

import io.netty.buffer.ByteBuf;
import io.netty.buffer.ByteBufAllocator;
import org.robograph.jipc.protocol.ClientFrame;
import org.robograph.jipc.protocol.ErrorCode;
import org.robograph.jipc.protocol.FrameWriter;
import org.robograph.jipc.protocol.Id;
import org.robograph.jipc.protocol.Json;
import org.robograph.jipc.protocol.NamePattern;
import org.robograph.jipc.protocol.RawJson;
import org.robograph.jipc.protocol.ServerFrame;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;

/**
 * The broker's behaviour on parsed frames: registration of names, subscriptions, routing of {@code pub}
 * and {@code query} by type, sender and receiver, replies, acknowledgements, duplicate suppression, the
 * catalog and the {@code $SYS/metrics} query. Knows nothing of TCP framing: any transport that turns its
 * input into {@link ClientFrame}s and gives each client a {@link ClientSession} can use it.
 */
public final class Broker {
    /** The query type answered by the broker itself with its metrics snapshot (a JIPC extension). */
    public static final String SYS_METRICS = "$SYS/metrics";
    /** The {@code from} of replies made by the broker itself. */
    public static final String SYS_NAME = "$SYS";

    private static final Logger LOG = LoggerFactory.getLogger(Broker.class);

    private final BrokerConfig config;
    private final BrokerMetrics metrics = new BrokerMetrics();
    private final ConcurrentHashMap<String, ClientSession> sessions = new ConcurrentHashMap<>();
    private final SubscriptionIndex subscriptions = new SubscriptionIndex();
    private final Catalog catalog = new Catalog();
    private final Map<String, DedupWindow> dedup = new LinkedHashMap<>(64, 0.75f, true) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<String, DedupWindow> eldest) {
            return size() > 10_000;
        }
    };
    private final AtomicLong seq = new AtomicLong();

    Broker(BrokerConfig config) {
        this.config = config;
    }

    public BrokerMetrics metrics() {
        return metrics;
    }

    BrokerConfig config() {
        return config;
    }

    Collection<ClientSession> sessions() {
        return sessions.values();
    }

    /** Claims the session's name; false when it is in use by a live client. */
    boolean register(ClientSession s) {
        ClientSession prev = sessions.putIfAbsent(s.name(), s);
        if (prev != null) {
            return false;
        }
        metrics.clients.incrementAndGet();
        return true;
    }

    /** Forgets everything about a client that went away. */
    void remove(ClientSession s) {
        s.closed();
        if (sessions.remove(s.name(), s)) {
            metrics.clients.decrementAndGet();
        }
        subscriptions.removeAll(s);
        catalog.forget(s.name(), s.publishedTypes);
    }

    /** Handles one frame of a client that said hello. Runs on the client's event loop. */
    void handle(ClientSession s, ClientFrame frame, ByteBufAllocator alloc) {
        if (frame instanceof ClientFrame.Pub p) {
            publish(s, p, alloc);
        } else if (frame instanceof ClientFrame.Sub sub) {
            subscribe(s, sub);
        } else if (frame instanceof ClientFrame.Unsub u) {
            subscriptions.remove(s, u.sid());
        } else if (frame instanceof ClientFrame.Query q) {
            query(s, q, alloc);
        } else if (frame instanceof ClientFrame.Reply r) {
            reply(s, r, alloc);
        } else if (frame instanceof ClientFrame.Define d) {
            catalog.define(d.type(), d.schemaJson(), d.schema(), d.latest(), d.doc(), s.name());
            s.publishedTypes.add(d.type());
            LOG.debug("event=define name={} type={} latest={}", s.name(), d.type(), d.latest());
        } else if (frame instanceof ClientFrame.Catalog c) {
            s.send(new ServerFrame.Catalog(c.qid(), catalog.entries(subscriptions)));
        } else if (frame instanceof ClientFrame.Ping ping) {
            s.send(new ServerFrame.Pong(ping.t()));
        } else if (frame instanceof ClientFrame.Hello) {
            s.send(error(ErrorCode.HELLO_REQUIRED, "hello was already accepted on this connection", "hello"));
        }
    }

    private void subscribe(ClientSession s, ClientFrame.Sub sub) {
        SubscriptionIndex.Entry e = new SubscriptionIndex.Entry(s, sub.sid(), sub.type(), sub.from().orElse(null),
                sub.self());
        if (!subscriptions.add(e, config.maxSubscriptions())) {
            s.send(error(ErrorCode.TOO_MANY_SUBSCRIPTIONS,
                    "at most " + config.maxSubscriptions() + " subscriptions per client", sub.sid()));
        }
    }

    private void publish(ClientSession s, ClientFrame.Pub p, ByteBufAllocator alloc) {
        metrics.msgsIn.increment();
        String ref = p.mid().map(Id::text).orElse("pub");
        if (p.ack() && p.mid().isEmpty()) {
            s.send(error(ErrorCode.MISSING_FIELD, "pub: 'ack' needs a 'mid'", ref));
            return;
        }
        Catalog.TypeInfo type = catalog.get(p.type());
        if (type != null && type.schema.isPresent()) {
            Optional<String> violation = validate(type, p.data());
            if (violation.isPresent()) {
                s.send(error(ErrorCode.INVALID_DATA, p.type() + ": " + violation.get(), ref));
                return;
            }
        }
        DedupWindow window = null;
        if (p.mid().isPresent()) {
            window = window(s.name());
            Object previous = window.get(p.mid().get().text());
            if (previous != null) {
                metrics.duplicates.increment();
                if (p.ack() && previous instanceof Integer delivered) {
                    s.send(ackFor(p, delivered));
                } else if (p.ack() && previous instanceof AckTracker pending) {
                    pending.extraAcks.incrementAndGet();
                }
                return;
            }
        }
        if (s.publishedTypes.add(p.type())) {
            catalog.notePublisher(p.type(), s.name());
        }
        boolean latest = type != null && type.latest;
        if (!p.ack()) {
            int delivered = route(s, p.type(), p.to().orElse(null), p.data(), p.mid().orElse(null), null, latest,
                    alloc, null, null);
            if (window != null) {
                window.put(p.mid().get().text(), delivered);
            }
            return;
        }
        AckTracker tracker = new AckTracker(s.name(), p, window);
        window.put(p.mid().get().text(), tracker);
        route(s, p.type(), p.to().orElse(null), p.data(), p.mid().orElse(null), null, latest, alloc, null, tracker);
        tracker.written(true);
    }

    private ServerFrame ackFor(ClientFrame.Pub p, int delivered) {
        Id mid = p.mid().orElseThrow();
        if (delivered == 0 && p.to().isPresent()) {
            metrics.noReceiver.increment();
            return error(ErrorCode.NO_RECEIVER, "no subscriber named " + p.to().get() + " receives " + p.type(),
                    mid.text());
        }
        return new ServerFrame.Ack(mid, delivered);
    }

    /**
     * Counts the deliveries of one acknowledged publish as they reach the receivers' sockets, and then
     * acknowledges to whichever connection holds the publisher's name: an ack is never sent for a message
     * still sitting in the broker's buffers. Starts with one guard count, released after routing.
     */
    private final class AckTracker implements ClientSession.Outcome {
        private final String publisher;
        private final ClientFrame.Pub pub;
        private final DedupWindow window;
        private final AtomicInteger pending = new AtomicInteger(1);
        private final AtomicInteger written = new AtomicInteger(-1);
        /** Duplicates of this publish that arrived before it was acknowledged: each gets the ack too. */
        final AtomicInteger extraAcks = new AtomicInteger();

        AckTracker(String publisher, ClientFrame.Pub pub, DedupWindow window) {
            this.publisher = publisher;
            this.pub = pub;
            this.window = window;
        }

        void expect() {
            pending.incrementAndGet();
        }

        @Override
        public void written(boolean success) {
            if (success) {
                written.incrementAndGet();
            }
            if (pending.decrementAndGet() == 0) {
                int delivered = written.get();
                window.put(pub.mid().orElseThrow().text(), delivered);
                ClientSession s = sessions.get(publisher);
                if (s != null) {
                    ServerFrame ack = ackFor(pub, delivered);
                    for (int i = extraAcks.get(); i > 0; i--) {
                        s.channel().write(ack, s.channel().voidPromise());
                    }
                    s.channel().writeAndFlush(ack, s.channel().voidPromise());
                }
            }
        }
    }

    private void query(ClientSession s, ClientFrame.Query q, ByteBufAllocator alloc) {
        metrics.msgsIn.increment();
        if (SYS_METRICS.equals(q.type())) {
            try {
                Map<String, Object> m = new LinkedHashMap<>(metrics.snapshot());
                m.put("subscriptions", subscriptions.size());
                m.put("types", catalog.size());
                s.send(new ServerFrame.Reply(q.qid(), SYS_NAME, RawJson.wrap(Json.MAPPER.writeValueAsBytes(m))));
            } catch (IOException e) {
                throw new IllegalStateException(e);
            }
            return;
        }
        Catalog.TypeInfo type = catalog.get(q.type());
        if (type != null && type.schema.isPresent()) {
            Optional<String> violation = validate(type, q.data());
            if (violation.isPresent()) {
                s.send(error(ErrorCode.INVALID_DATA, q.type() + ": " + violation.get(), q.qid().text()));
                return;
            }
        }
        Set<String> receivers = ConcurrentHashMap.newKeySet();
        synchronized (s.pendingQueries) {
            s.pendingQueries.put(q.qid().text(), receivers);
        }
        int delivered = route(s, q.type(), q.to().orElse(null), q.data(), null, q.qid(), false, alloc, receivers,
                null);
        if (delivered == 0) {
            synchronized (s.pendingQueries) {
                s.pendingQueries.remove(q.qid().text());
            }
            metrics.noReceiver.increment();
            s.send(error(ErrorCode.NO_RECEIVER, "no subscriber answers " + q.type()
                    + q.to().map(t -> " as " + t).orElse(""), q.qid().text()));
        }
    }

    private void reply(ClientSession s, ClientFrame.Reply r, ByteBufAllocator alloc) {
        ClientSession requester = sessions.get(r.to());
        if (requester == null) {
            s.send(error(ErrorCode.NO_RECEIVER, "requester " + r.to() + " is not connected", r.qid().text()));
            return;
        }
        boolean known;
        synchronized (requester.pendingQueries) {
            Set<String> receivers = requester.pendingQueries.get(r.qid().text());
            known = receivers != null && receivers.contains(s.name());
            if (known) {
                requester.pendingQueries.remove(r.qid().text());
            }
        }
        if (!known) {
            s.send(error(ErrorCode.UNKNOWN_QUERY, "no open query " + r.qid() + " of " + r.to() + " sent to you",
                    r.qid().text()));
            return;
        }
        ByteBuf buf = alloc.ioBuffer(r.data().length() + 64);
        FrameWriter.write(new ServerFrame.Reply(r.qid(), s.name(), r.data()), buf);
        requester.deliver(buf, false, null, null, null);
    }

    /**
     * Delivers one message to every matching subscriber: type, {@code from} filter and {@code self} of the
     * subscription, {@code to} of the publish, and the receiver's access rights. Encodes it once.
     */
    private int route(ClientSession sender, String type, NamePattern to, RawJson data, Id mid, Id qid, boolean latest,
                      ByteBufAllocator alloc, Set<String> receiverNames, AckTracker tracker) {
        SubscriptionIndex.Target[] targets = subscriptions.resolve(type);
        if (targets.length == 0) {
            return 0;
        }
        String from = sender.name();
        boolean addressed = to != null;
        ByteBuf encoded = null;
        int delivered = 0;
        for (SubscriptionIndex.Target t : targets) {
            ClientSession r = t.session();
            if (!t.accepts(sender) || (addressed && !to.matches(r.name()))) {
                continue;
            }
            if (!r.principal().permissions().isUnrestricted()
                    && !r.principal().permissions().mayReceive(type, from, addressed)) {
                continue;
            }
            if (encoded == null) {
                encoded = alloc.ioBuffer(data.length() + type.length() + from.length() + 128);
                FrameWriter.writeMsg(type, from, addressed ? to.toString() : null, System.currentTimeMillis(),
                        seq.incrementAndGet(), data, mid, qid, encoded);
            }
            if (receiverNames != null) {
                receiverNames.add(r.name());
            }
            if (tracker != null) {
                tracker.expect();
            }
            if (r.deliver(encoded.retainedDuplicate(), latest, type, from, tracker)) {
                delivered++;
            } else {
                if (receiverNames != null) {
                    receiverNames.remove(r.name());
                }
                if (tracker != null) {
                    tracker.written(false);
                }
            }
        }
        if (encoded != null) {
            encoded.release();
        }
        return delivered;
    }

    private static Optional<String> validate(Catalog.TypeInfo type, RawJson data) {
        try (com.fasterxml.jackson.core.JsonParser p = Json.MAPPER.getFactory().createParser(data.bytes())) {
            return type.schema.get().violation(p);
        } catch (IOException e) {
            return Optional.of("data is not valid JSON");
        }
    }

    private DedupWindow window(String name) {
        synchronized (dedup) {
            return dedup.computeIfAbsent(name, n -> new DedupWindow(config.dedupWindow()));
        }
    }

    /** Names of connected clients, for logs and tests. */
    List<String> clientNames() {
        return new ArrayList<>(sessions.keySet());
    }

    static ServerFrame.Error error(String code, String message, String ref) {
        return new ServerFrame.Error(code, message, Optional.ofNullable(ref));
    }

    /** The most recent {@code mid}s of one sender, with the delivered count each got. */
    static final class DedupWindow {
        private final LinkedHashMap<String, Object> seen;

        DedupWindow(int size) {
            this.seen = new LinkedHashMap<>(64, 0.75f, false) {
                @Override
                protected boolean removeEldestEntry(Map.Entry<String, Object> eldest) {
                    return size() > size;
                }
            };
        }

        /** The delivered count, the pending {@link AckTracker}, or null when not seen. */
        synchronized Object get(String mid) {
            return seen.get(mid);
        }

        synchronized void put(String mid, Object deliveredOrPending) {
            seen.put(mid, deliveredOrPending);
        }
    }
}
