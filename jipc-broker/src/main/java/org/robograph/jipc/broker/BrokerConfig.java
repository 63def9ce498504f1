package org.robograph.jipc.broker;

import io.netty.handler.ssl.SslContext;
import org.robograph.jipc.broker.acl.AclPolicy;

import java.time.Duration;
import java.util.Objects;
import java.util.Optional;

/**
 * Everything a broker is started with. Build with {@link #builder()}; every option has a default.
 *
 * @param port            TCP port; 0 picks a free one
 * @param bind            address to listen on
 * @param acl             the access-control list; empty means the open broker (loopback only unless insecure)
 * @param tls             server TLS context (client certificates are required if it was built so)
 * @param insecure        allow the open broker on a non-loopback address
 * @param maxFrame        largest frame body accepted and announced in {@code welcome}
 * @param maxSubscriptions subscriptions per client
 * @param idleTimeout     a client silent this long is closed ({@code error idle_timeout})
 * @param helloTimeout    a connection that has not said hello after this long is closed
 * @param lowWaterMark    outbound bytes below which a paused consumer is writable again
 * @param highWaterMark   outbound bytes above which {@code latest} types are conflated for a consumer
 * @param maxOutbound     outbound bytes above which a consumer is disconnected with {@code slow_consumer}
 * @param dedupWindow     how many recent {@code mid}s per sender are remembered to drop duplicates
 * @param maxErrors       consecutive bad frames after which a connection is closed
 * @param ioThreads       Netty worker threads; 0 means half the cores (at least one)
 */
public record BrokerConfig(int port, String bind, Optional<AclPolicy> acl, Optional<SslContext> tls, boolean insecure,
                           int maxFrame, int maxSubscriptions, Duration idleTimeout, Duration helloTimeout,
                           int lowWaterMark, int highWaterMark, long maxOutbound, int dedupWindow, int maxErrors,
                           int ioThreads) {
    /** The default TCP port. */
    public static final int DEFAULT_PORT = 1381;

    public BrokerConfig {
        Objects.requireNonNull(bind);
        Objects.requireNonNull(acl);
        Objects.requireNonNull(tls);
        if (lowWaterMark > highWaterMark || highWaterMark > maxOutbound) {
            throw new IllegalArgumentException("need lowWaterMark <= highWaterMark <= maxOutbound");
        }
    }

    public static Builder builder() {
        return new Builder();
    }

    /** Builder with the defaults of the CLI. */
    public static final class Builder {
        private int port = DEFAULT_PORT;
        private String bind = "127.0.0.1";
        private AclPolicy acl;
        private SslContext tls;
        private boolean insecure;
        private int maxFrame = 1 << 20;
        private int maxSubscriptions = 256;
        private Duration idleTimeout = Duration.ofSeconds(60);
        private Duration helloTimeout = Duration.ofSeconds(10);
        private int lowWaterMark = 1 << 20;
        private int highWaterMark = 4 << 20;
        private long maxOutbound = 64L << 20;
        private int dedupWindow = 4096;
        private int maxErrors = 10;
        private int ioThreads;

        public Builder port(int v) {
            port = v;
            return this;
        }

        public Builder bind(String v) {
            bind = v;
            return this;
        }

        public Builder acl(AclPolicy v) {
            acl = v;
            return this;
        }

        public Builder tls(SslContext v) {
            tls = v;
            return this;
        }

        public Builder insecure(boolean v) {
            insecure = v;
            return this;
        }

        public Builder maxFrame(int v) {
            maxFrame = v;
            return this;
        }

        public Builder maxSubscriptions(int v) {
            maxSubscriptions = v;
            return this;
        }

        public Builder idleTimeout(Duration v) {
            idleTimeout = v;
            return this;
        }

        public Builder helloTimeout(Duration v) {
            helloTimeout = v;
            return this;
        }

        /** Outbound buffering per consumer: conflation starts above {@code high}, disconnection above {@code max}. */
        public Builder outboundLimits(int low, int high, long max) {
            lowWaterMark = low;
            highWaterMark = high;
            maxOutbound = max;
            return this;
        }

        public Builder dedupWindow(int v) {
            dedupWindow = v;
            return this;
        }

        public Builder maxErrors(int v) {
            maxErrors = v;
            return this;
        }

        public Builder ioThreads(int v) {
            ioThreads = v;
            return this;
        }

        public BrokerConfig build() {
            return new BrokerConfig(port, bind, Optional.ofNullable(acl), Optional.ofNullable(tls), insecure, maxFrame,
                    maxSubscriptions, idleTimeout, helloTimeout, lowWaterMark, highWaterMark, maxOutbound, dedupWindow,
                    maxErrors, ioThreads);
        }
    }
}
