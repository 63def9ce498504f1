package org.robograph.agent.can.socketcand;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.BufferedInputStream;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.agent.can.CanBusException;
import org.robograph.agent.can.CanFilter;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.LoopbackCanBus;

/** Client and server over loopback TCP (tag "socket": exclude with -DexcludedGroups=socket). */
@Tag("socket")
class SocketcandServerTest {
    private static final Duration DEADLINE = Duration.ofSeconds(5);

    private LoopbackCanBus.Network network;
    private SocketcandServer server;

    @BeforeEach
    void start() throws Exception {
        network = LoopbackCanBus.network();
        server = SocketcandServer.startLocal(network, "can0");
    }

    @AfterEach
    void stop() {
        server.close();
        network.close();
    }

    @Test
    void framesCrossBetweenTheLoopbackNetworkAndATcpClient() throws Exception {
        LoopbackCanBus local = network.openNode("sim");
        try (SocketcandCanBus remote = SocketcandCanBus.connect("127.0.0.1", server.port(), "can0")) {
            remote.send(CanFrame.standard(0x201, (byte) 0x10, (byte) 0x00));
            assertThat(local.receive(DEADLINE)).contains(CanFrame.standard(0x201, (byte) 0x10, (byte) 0x00));
            local.send(CanFrame.extended(0x1ABCDEF0, new byte[] {1, 2, 3, 4, 5, 6, 7, 8}));
            local.send(CanFrame.remote(0x181, false, 8));
            assertThat(remote.receive(DEADLINE)).contains(CanFrame.extended(0x1ABCDEF0, new byte[] {1, 2, 3, 4, 5, 6, 7, 8}));
            assertThat(remote.receive(DEADLINE)).contains(CanFrame.remote(0x181, false, 8));
        }
    }

    @Test
    void twoTcpClientsSeeEachOthersFramesButNotTheirOwn() throws Exception {
        try (SocketcandCanBus a = SocketcandCanBus.connect("127.0.0.1", server.port(), "can0");
             SocketcandCanBus b = SocketcandCanBus.connect("127.0.0.1", server.port(), "can0")) {
            a.send(CanFrame.standard(0x701, (byte) 5));
            assertThat(b.receive(DEADLINE)).contains(CanFrame.standard(0x701, (byte) 5));
            assertThat(a.receive(Duration.ofMillis(100))).isEmpty();
        }
    }

    @Test
    void clientFiltersApplyLocally() throws Exception {
        LoopbackCanBus local = network.openNode("sim");
        try (SocketcandCanBus remote = SocketcandCanBus.connect("127.0.0.1", server.port(), "can0")) {
            remote.setFilters(List.of(CanFilter.standard(0x182)));
            local.send(CanFrame.standard(0x181));
            local.send(CanFrame.standard(0x182));
            assertThat(remote.receive(DEADLINE)).contains(CanFrame.standard(0x182));
        }
    }

    @Test
    void openingAnUnknownBusIsRefusedWithTheServersError() {
        assertThatThrownBy(() -> SocketcandCanBus.connect("127.0.0.1", server.port(), "can7"))
                .isInstanceOf(CanBusException.class)
                .hasMessageContaining("open can7 refused")
                .hasMessageContaining("< error could not open bus >");
    }

    @Test
    void connectingWhereNothingListensFailsClearly() throws Exception {
        int port;
        try (var s = new java.net.ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            port = s.getLocalPort();
        }
        assertThatThrownBy(() -> SocketcandCanBus.connect("127.0.0.1", port, "can0"))
                .isInstanceOf(CanBusException.class).hasMessageContaining("cannot connect");
    }

    @Test
    void malformedSendIsAnsweredWithAnErrorAndTheConnectionStaysUp() throws Exception {
        LoopbackCanBus local = network.openNode("sim");
        try (RawClient c = new RawClient(server.port())) {
            assertThat(c.next()).isEqualTo("< hi >");
            c.send("< open can0 >");
            assertThat(c.next()).isEqualTo("< ok >");
            c.send("< rawmode >");
            assertThat(c.next()).isEqualTo("< ok >");
            c.send("< send 12G 1 00 >");
            assertThat(c.next()).startsWith("< error ").contains("can_id '12G' is not a hex number");
            c.send("< fly 1 >");
            assertThat(c.next()).isEqualTo("< error unknown command >");
            c.send("< send 123 1 AB >");
            assertThat(local.receive(DEADLINE)).contains(CanFrame.standard(0x123, (byte) 0xAB));
            c.send("< echo >");
            assertThat(c.next()).isEqualTo("< echo >");
        }
    }

    @Test
    void unknownBusClosesTheConnectionAsSocketcandDoes() throws Exception {
        try (RawClient c = new RawClient(server.port())) {
            assertThat(c.next()).isEqualTo("< hi >");
            c.send("< open vcan9 >");
            assertThat(c.next()).isEqualTo("< error could not open bus >");
            assertThat(c.atEnd()).isTrue();
        }
    }

    @Test
    void malformedFrameFromTheServerIsReportedAndLaterFramesStillArrive() throws Exception {
        try (var fake = new java.net.ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            Thread t = new Thread(() -> {
                try (Socket s = fake.accept()) {
                    InputStream in = new BufferedInputStream(s.getInputStream());
                    OutputStream out = s.getOutputStream();
                    out.write("< hi >".getBytes(StandardCharsets.US_ASCII));
                    SocketcandProtocol.readElement(in);
                    out.write("< ok >".getBytes(StandardCharsets.US_ASCII));
                    SocketcandProtocol.readElement(in);
                    out.write("< ok >< frame 12X 1.0 00 >< frame 123 1.000001 AB >".getBytes(StandardCharsets.US_ASCII));
                    out.flush();
                    SocketcandProtocol.readElement(in);
                } catch (Exception ignored) {
                    // test server ends with the test
                }
            });
            t.setDaemon(true);
            t.start();
            try (SocketcandCanBus bus = SocketcandCanBus.connect("127.0.0.1", fake.getLocalPort(), "can0")) {
                LinkedBlockingQueue<CanBusException> errors = new LinkedBlockingQueue<>();
                bus.onError(errors::add);
                assertThat(bus.receive(DEADLINE)).contains(CanFrame.standard(0x123, (byte) 0xAB));
                assertThat(bus.protocolErrors()).isEqualTo(1);
            }
        }
    }

    /** A bare TCP client that speaks the protocol by hand. */
    private static final class RawClient implements AutoCloseable {
        private final Socket socket;
        private final InputStream in;
        private final LinkedBlockingQueue<String> received = new LinkedBlockingQueue<>();
        private volatile boolean ended;

        RawClient(int port) throws Exception {
            socket = new Socket(InetAddress.getLoopbackAddress(), port);
            in = new BufferedInputStream(socket.getInputStream());
            Thread t = new Thread(() -> {
                try {
                    var e = SocketcandProtocol.readElement(in);
                    while (e.isPresent()) {
                        received.add(e.get());
                        e = SocketcandProtocol.readElement(in);
                    }
                } catch (Exception ignored) {
                    // socket closed
                }
                ended = true;
                received.add("<eof>");
            });
            t.setDaemon(true);
            t.start();
        }

        void send(String element) throws Exception {
            socket.getOutputStream().write(element.getBytes(StandardCharsets.US_ASCII));
            socket.getOutputStream().flush();
        }

        String next() throws Exception {
            String s = received.poll(DEADLINE.toMillis(), TimeUnit.MILLISECONDS);
            assertThat(s).as("an element within %s", DEADLINE).isNotNull();
            return s;
        }

        boolean atEnd() throws Exception {
            return next().equals("<eof>") && ended;
        }

        @Override
        public void close() throws Exception {
            socket.close();
        }
    }
}
