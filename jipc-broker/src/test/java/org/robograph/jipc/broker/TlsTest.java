package org.robograph.jipc.broker;

import io.netty.handler.ssl.ClientAuth;
import io.netty.handler.ssl.SslContextBuilder;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.testutil.Brokers;
import org.robograph.jipc.testutil.TestCertificates;

import java.nio.file.Path;
import java.time.Duration;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** TLS with certificates made by the test: server-only, and with required client certificates. */
class TlsTest {
    @TempDir
    static Path dir;
    static TestCertificates certs;

    @BeforeAll
    static void makeCertificates() throws Exception {
        certs = new TestCertificates(dir);
    }

    private static JipcClient.Builder client(BrokerServer b, String name) {
        return JipcClient.builder().address("127.0.0.1", b.port()).name(name)
                .backoff(Duration.ofMillis(50), Duration.ofMillis(200));
    }

    @Test
    void messagesFlowOverTls() throws Exception {
        try (BrokerServer b = BrokerServer.start(Brokers.config()
                .tls(SslContextBuilder.forServer(certs.serverCert, certs.serverKey).build()).build());
             JipcClient sub = client(b, "sub").tls(certs.caCert).build();
             JipcClient pub = client(b, "pub").tls(certs.caCert).build()) {
            sub.connect().get(10, TimeUnit.SECONDS);
            pub.connect().get(10, TimeUnit.SECONDS);
            BlockingQueue<Message> got = new LinkedBlockingQueue<>();
            sub.subscribe("T", got::add);
            sub.catalog().get(5, TimeUnit.SECONDS);
            assertThat(pub.publishAcked("T", Map.of("secret", 42)).get(5, TimeUnit.SECONDS)).isEqualTo(1);
            assertThat(got.poll(5, TimeUnit.SECONDS).data()).containsEntry("secret", 42);
        }
    }

    @Test
    void clientThatDoesNotTrustTheServerNeverConnects() throws Exception {
        try (BrokerServer b = BrokerServer.start(Brokers.config()
                .tls(SslContextBuilder.forServer(certs.serverCert, certs.serverKey).build()).build());
             JipcClient c = client(b, "doubter").tls(certs.otherCaCert).build()) {
            assertThatThrownBy(() -> c.connect().get(1500, TimeUnit.MILLISECONDS)).isInstanceOf(TimeoutException.class);
            assertThat(b.clientNames()).isEmpty();
        }
    }

    @Test
    void requiredClientCertificateIsEnforced() throws Exception {
        try (BrokerServer b = BrokerServer.start(Brokers.config()
                .tls(SslContextBuilder.forServer(certs.serverCert, certs.serverKey).trustManager(certs.caCert)
                        .clientAuth(ClientAuth.REQUIRE).build()).build());
             JipcClient anonymous = client(b, "anon").tls(certs.caCert).build();
             JipcClient holder = client(b, "r1/nav").tls(certs.caCert, certs.clientCert, certs.clientKey).build()) {
            holder.connect().get(10, TimeUnit.SECONDS);
            assertThatThrownBy(() -> anonymous.connect().get(1500, TimeUnit.MILLISECONDS))
                    .isInstanceOf(TimeoutException.class);
            assertThat(b.clientNames()).containsExactly("r1/nav");
        }
    }
}
