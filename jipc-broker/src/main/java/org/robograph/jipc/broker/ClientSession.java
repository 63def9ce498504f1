package org.robograph.jipc.broker;

import io.netty.buffer.ByteBuf;
import io.netty.channel.Channel;
import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelOutboundBuffer;
import io.netty.channel.EventLoop;
import io.netty.util.internal.PlatformDependent;
import org.robograph.jipc.broker.acl.Principal;
import org.robograph.jipc.protocol.ErrorCode;
import org.robograph.jipc.protocol.ServerFrame;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

import java.util.HashSet;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import java.util.Queue;
import java.util.Set;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * One connected client (after {@code hello}): its name, permissions, and its outbound path with
 * back-pressure. Messages from senders on other event loops are queued and written by this client's own
 * event loop in one batch. While the channel is above its high water mark, {@code latest} messages are
 * conflated per (type, sender); past {@code maxOutbound} bytes the client is disconnected with
 * {@code slow_consumer}. The channel may be any transport whose pipeline encodes framed {@link ByteBuf}s
 * and {@link ServerFrame}s.
 */
final class ClientSession {
    private static final Logger LOG = LoggerFactory.getLogger(ClientSession.class);
    private static final int DRAIN_BATCH = 4096;

    private record Delivery(ByteBuf frame, boolean latest, String key, Outcome outcome) {
    }

    /** Told whether one delivery was written to the receiver's socket (for acknowledged publishes). */
    @FunctionalInterface
    interface Outcome {
        void written(boolean success);
    }

    private final Channel channel;
    private final Principal principal;
    private final String sessionId;
    private final BrokerMetrics metrics;
    private final long maxOutbound;
    private final Queue<Delivery> inbox = PlatformDependent.newMpscQueue();
    private final AtomicBoolean drainScheduled = new AtomicBoolean();
    private final Runnable drainTask = this::drain;
    private final Map<String, Delivery> conflated = new LinkedHashMap<>();
    /** Types this client defined or published (event-loop confined). */
    final Set<String> publishedTypes = new HashSet<>();
    /** Queries of this client awaiting a reply: qid to the names they were delivered to. */
    final Map<String, Set<String>> pendingQueries = new LinkedHashMap<>(16, 0.75f, false) {
        @Override
        protected boolean removeEldestEntry(Map.Entry<String, Set<String>> eldest) {
            return size() > 10_000;
        }
    };
    private boolean needsFlush;
    private volatile boolean closing;

    ClientSession(Channel channel, Principal principal, String sessionId, BrokerMetrics metrics, long maxOutbound) {
        this.channel = channel;
        this.principal = principal;
        this.sessionId = sessionId;
        this.metrics = metrics;
        this.maxOutbound = maxOutbound;
    }

    String name() {
        return principal.name();
    }

    Principal principal() {
        return principal;
    }

    String sessionId() {
        return sessionId;
    }

    Channel channel() {
        return channel;
    }

    boolean isClosing() {
        return closing;
    }

    /**
     * Hands a framed message (ownership passes) to this client from any thread. Returns false when the
     * client is going away and the message was dropped.
     */
    boolean deliver(ByteBuf frame, boolean latest, String type, String from, Outcome outcome) {
        if (closing) {
            frame.release();
            return false;
        }
        EventLoop loop = channel.eventLoop();
        String key = latest ? type + '\u0000' + from : null;
        if (loop.inEventLoop()) {
            write(frame, latest, key, outcome);
        } else {
            inbox.offer(new Delivery(frame, latest, key, outcome));
            if (!drainScheduled.getAndSet(true)) {
                loop.execute(drainTask);
            }
        }
        return true;
    }

    private void drain() {
        drainScheduled.set(false);
        Delivery d;
        int n = 0;
        while ((d = inbox.poll()) != null) {
            write(d.frame(), d.latest(), d.key(), d.outcome());
            if (++n == DRAIN_BATCH && !inbox.isEmpty()) {
                if (!drainScheduled.getAndSet(true)) {
                    channel.eventLoop().execute(drainTask);
                }
                break;
            }
        }
        flushIfNeeded();
    }

    private void write(ByteBuf frame, boolean latest, String key, Outcome outcome) {
        if (closing) {
            dropped(frame, outcome);
            return;
        }
        if (!channel.isWritable()) {
            if (latest) {
                Delivery old = conflated.put(key, new Delivery(frame, true, key, outcome));
                if (old != null) {
                    dropped(old.frame(), old.outcome());
                    metrics.drops.increment();
                }
                return;
            }
            if (pendingOutboundBytes() > maxOutbound) {
                dropped(frame, outcome);
                slowConsumer();
                return;
            }
        } else if (!conflated.isEmpty()) {
            writeConflated();
        }
        writeOne(frame, outcome);
        markFlush();
    }

    private void writeOne(ByteBuf frame, Outcome outcome) {
        if (outcome == null) {
            channel.write(frame, channel.voidPromise());
        } else {
            channel.write(frame).addListener(f -> outcome.written(f.isSuccess()));
        }
        metrics.msgsOut.increment();
    }

    private static void dropped(ByteBuf frame, Outcome outcome) {
        frame.release();
        if (outcome != null) {
            outcome.written(false);
        }
    }

    private void writeConflated() {
        for (Iterator<Delivery> it = conflated.values().iterator(); it.hasNext(); ) {
            Delivery d = it.next();
            writeOne(d.frame(), d.outcome());
            it.remove();
        }
        markFlush();
    }

    private void markFlush() {
        if (!needsFlush) {
            needsFlush = true;
            FlushBatch.add(this);
        }
    }

    /** Sends a frame of the broker's own to this client from its event loop (flushed at the end of the batch). */
    void send(ServerFrame frame) {
        if (!closing) {
            channel.write(frame, channel.voidPromise());
            markFlush();
        }
    }

    void flushIfNeeded() {
        if (needsFlush) {
            needsFlush = false;
            channel.flush();
        }
    }

    /** Called on this client's event loop when the channel went below its low water mark. */
    void onWritable() {
        if (!conflated.isEmpty() && !closing) {
            writeConflated();
            flushIfNeeded();
        }
    }

    private long pendingOutboundBytes() {
        ChannelOutboundBuffer ob = channel.unsafe().outboundBuffer();
        return ob == null ? 0 : ob.totalPendingWriteBytes();
    }

    private void slowConsumer() {
        closing = true;
        metrics.slowConsumers.increment();
        LOG.warn("event=slow_consumer name={} session={} pendingBytes={}", name(), sessionId, pendingOutboundBytes());
        channel.writeAndFlush(new ServerFrame.Error(ErrorCode.SLOW_CONSUMER,
                "outbound buffer above " + maxOutbound + " bytes; disconnected", Optional.empty()));
        channel.close();
        releaseQueued();
    }

    /** Marks the session gone and frees whatever is still queued for it. Event loop only. */
    void closed() {
        closing = true;
        releaseQueued();
    }

    /** Closes the connection after telling the client why. */
    void closeWith(ServerFrame.Error error) {
        closing = true;
        channel.writeAndFlush(error).addListener(ChannelFutureListener.CLOSE);
    }

    private void releaseQueued() {
        conflated.values().forEach(d -> dropped(d.frame(), d.outcome()));
        conflated.clear();
        Delivery d;
        while ((d = inbox.poll()) != null) {
            dropped(d.frame(), d.outcome());
        }
    }

    @Override
    public String toString() {
        return name() + "#" + sessionId;
    }
}
