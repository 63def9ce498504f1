package org.robograph.agent.can.socketcand;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.net.Socket;
import java.time.Clock;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanBusException;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.LoopbackCanBus;

/**
 * A small socketcand-compatible server that puts each TCP client on a {@link LoopbackCanBus}
 * network as its own node, so a simulator and an agent in different processes share one bus.
 * It speaks the subset a raw-mode client needs: {@code open}, {@code rawmode}, {@code bcmmode},
 * {@code echo}, {@code send}, {@code sendrtr}; frames go out as {@code < frame ... >}.
 *
 * <p>As socketcand: opening an unknown bus answers {@code < error could not open bus >} and closes
 * the connection; an unknown command answers {@code < error unknown command >} and keeps it. Unlike
 * socketcand, which only logs a malformed {@code send}, this server also answers
 * {@code < error syntax ... >} so that the client can see what was wrong; the connection stays up.
 */
public final class SocketcandServer implements AutoCloseable {
    private final LoopbackCanBus.Network network;
    private final String busName;
    private final Clock clock;
    private final ServerSocket server;
    private final Thread acceptor;
    private final Set<Socket> clients = ConcurrentHashMap.newKeySet();
    private volatile boolean closed;

    private SocketcandServer(LoopbackCanBus.Network network, String busName, Clock clock, ServerSocket server) {
        this.network = network;
        this.busName = busName;
        this.clock = clock;
        this.server = server;
        this.acceptor = new Thread(this::acceptLoop, "socketcand-server-" + busName);
        acceptor.setDaemon(true);
        acceptor.start();
    }

    /** Serves {@code network} as bus {@code busName} on {@code bindAddress:port} (port 0: any free port). */
    public static SocketcandServer start(LoopbackCanBus.Network network, String busName, InetAddress bindAddress, int port)
            throws CanBusException {
        try {
            ServerSocket s = new ServerSocket();
            s.bind(new InetSocketAddress(bindAddress, port));
            return new SocketcandServer(network, busName, Clock.systemUTC(), s);
        } catch (IOException e) {
            throw new CanBusException("socketcand server: cannot listen on " + bindAddress + ":" + port + ": " + e.getMessage(), e);
        }
    }

    /** Serves on the loopback address and a free port. */
    public static SocketcandServer startLocal(LoopbackCanBus.Network network, String busName) throws CanBusException {
        return start(network, busName, InetAddress.getLoopbackAddress(), 0);
    }

    public int port() {
        return server.getLocalPort();
    }

    public String busName() {
        return busName;
    }

    /** Clients currently connected. */
    public int clientCount() {
        return clients.size();
    }

    @Override
    public void close() {
        closed = true;
        try {
            server.close();
        } catch (IOException ignored) {
            // shutting down
        }
        for (Socket c : clients) {
            closeQuietly(c);
        }
    }

    private void acceptLoop() {
        while (!closed) {
            try {
                Socket s = server.accept();
                s.setTcpNoDelay(true);
                clients.add(s);
                Thread t = new Thread(() -> serve(s), "socketcand-client-" + s.getRemoteSocketAddress());
                t.setDaemon(true);
                t.start();
            } catch (IOException e) {
                if (!closed) {
                    continue;
                }
                return;
            }
        }
    }

    private void serve(Socket socket) {
        LoopbackCanBus node = null;
        CanBus.Registration forwarding = null;
        try (socket) {
            InputStream in = new BufferedInputStream(socket.getInputStream());
            OutputStream out = socket.getOutputStream();
            write(out, "< hi >");
            Mode mode = Mode.NO_BUS;
            Optional<String> next;
            while ((next = SocketcandProtocol.readElement(in)).isPresent()) {
                String element = next.get();
                List<String> w;
                try {
                    w = SocketcandProtocol.words(element);
                } catch (SocketcandProtocolException e) {
                    write(out, "< error unknown command >");
                    continue;
                }
                String verb = w.get(0);
                if (mode == Mode.NO_BUS) {
                    if (verb.equals("open") && w.size() == 2) {
                        if (!w.get(1).equals(busName)) {
                            write(out, "< error could not open bus >");
                            return;
                        }
                        node = network.openNode("socketcand:" + socket.getRemoteSocketAddress());
                        mode = Mode.BCM;
                        write(out, "< ok >");
                    } else {
                        write(out, "< error unknown command >");
                    }
                    continue;
                }
                switch (verb) {
                    case "echo" -> write(out, element);
                    case "rawmode" -> {
                        if (forwarding == null) {
                            forwarding = node.onReceive(f -> forward(out, socket, f));
                        }
                        mode = Mode.RAW;
                        write(out, "< ok >");
                    }
                    case "bcmmode" -> {
                        if (forwarding != null) {
                            forwarding.close();
                            forwarding = null;
                        }
                        mode = Mode.BCM;
                        write(out, "< ok >");
                    }
                    case "send", "sendrtr" -> {
                        try {
                            node.send(SocketcandProtocol.parseSend(element));
                        } catch (SocketcandProtocolException e) {
                            write(out, SocketcandProtocol.element("error", e.getMessage().replace('<', '(').replace('>', ')')));
                        }
                    }
                    default -> write(out, "< error unknown command >");
                }
            }
        } catch (IOException e) {
            // the client went away; its node goes with it
        } finally {
            if (forwarding != null) {
                forwarding.close();
            }
            if (node != null) {
                node.close();
            }
            clients.remove(socket);
        }
    }

    private void forward(OutputStream out, Socket socket, CanFrame frame) {
        try {
            write(out, SocketcandProtocol.frame(frame, clock.instant()));
        } catch (IOException e) {
            closeQuietly(socket);
        }
    }

    private static void write(OutputStream out, String element) throws IOException {
        synchronized (out) {
            out.write(SocketcandProtocol.ascii(element));
            out.flush();
        }
    }

    private static void closeQuietly(Socket s) {
        try {
            s.close();
        } catch (IOException ignored) {
            // closing
        }
    }

    private enum Mode { NO_BUS, BCM, RAW }
}
