package org.robograph.agent.can.socketcand;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.time.Duration;
import java.util.List;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.Consumer;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanBusException;
import org.robograph.agent.can.CanFilter;
import org.robograph.agent.can.CanFrame;
import org.robograph.agent.can.internal.ReceiveQueue;

/**
 * A CAN bus reached over TCP through a socketcand daemon (or a {@link SocketcandServer}) in raw
 * mode. Socketcand raw mode has no server-side filters, so filters apply here. Malformed elements
 * from the server are reported to the error listeners and counted; the connection stays up, as
 * socketcand itself keeps it.
 */
public final class SocketcandCanBus implements CanBus {
    private static final Duration HANDSHAKE_TIMEOUT = Duration.ofSeconds(5);

    private final String name;
    private final Socket socket;
    private final InputStream in;
    private final OutputStream out;
    private final ReceiveQueue receiver = new ReceiveQueue(4096);
    private final List<Consumer<CanBusException>> errorListeners = new CopyOnWriteArrayList<>();
    private final AtomicLong protocolErrors = new AtomicLong();
    private final Thread reader;
    private volatile boolean closed;
    private volatile CanBusException lostConnection;

    private SocketcandCanBus(String name, Socket socket) throws IOException {
        this.name = name;
        this.socket = socket;
        this.in = new BufferedInputStream(socket.getInputStream());
        this.out = socket.getOutputStream();
        this.reader = new Thread(this::readLoop, "socketcand-" + name);
        reader.setDaemon(true);
    }

    /** Connects to {@code host:port}, opens {@code bus} and switches to raw mode. */
    public static SocketcandCanBus connect(String host, int port, String bus) throws CanBusException {
        String name = "socketcand:" + host + ":" + port + "/" + bus;
        Socket socket = new Socket();
        try {
            socket.connect(new InetSocketAddress(host, port), (int) HANDSHAKE_TIMEOUT.toMillis());
            socket.setTcpNoDelay(true);
            socket.setSoTimeout((int) HANDSHAKE_TIMEOUT.toMillis());
            SocketcandCanBus b = new SocketcandCanBus(name, socket);
            b.expect("< hi >", "greeting");
            b.write(SocketcandProtocol.element("open", bus));
            b.expect("< ok >", "open " + bus);
            b.write(SocketcandProtocol.element("rawmode"));
            b.expect("< ok >", "rawmode");
            socket.setSoTimeout(0);
            b.reader.start();
            return b;
        } catch (SocketTimeoutException e) {
            closeQuietly(socket);
            throw new CanBusException(name + ": no answer from socketcand within " + HANDSHAKE_TIMEOUT.toSeconds() + " s", e);
        } catch (CanBusException e) {
            closeQuietly(socket);
            throw e;
        } catch (IOException e) {
            closeQuietly(socket);
            throw new CanBusException(name + ": cannot connect: " + e.getMessage(), e);
        }
    }

    private void expect(String wanted, String step) throws IOException {
        Optional<String> got = SocketcandProtocol.readElement(in);
        if (got.isEmpty()) {
            throw new CanBusException(name + ": connection closed by socketcand during " + step);
        }
        if (!SocketcandProtocol.words(got.get()).equals(SocketcandProtocol.words(wanted))) {
            throw new SocketcandProtocolException(got.get(), name + ": " + step + " refused, expected '" + wanted + "'");
        }
    }

    @Override
    public String name() {
        return name;
    }

    @Override
    public void send(CanFrame frame) throws CanBusException {
        if (closed) {
            throw new CanBusException(name + " is closed");
        }
        if (lostConnection != null) {
            throw new CanBusException(name + ": connection lost", lostConnection);
        }
        try {
            write(SocketcandProtocol.send(frame));
        } catch (IOException e) {
            throw new CanBusException(name + ": cannot send " + frame + ": " + e.getMessage(), e);
        }
    }

    private void write(String element) throws IOException {
        synchronized (out) {
            out.write(SocketcandProtocol.ascii(element));
            out.flush();
        }
    }

    @Override
    public Registration onReceive(Consumer<CanFrame> listener) {
        return receiver.addListener(Objects.requireNonNull(listener, "listener"));
    }

    /** Called with every malformed or error element the server sends, and when the connection drops. */
    public Registration onError(Consumer<CanBusException> listener) {
        errorListeners.add(listener);
        return () -> errorListeners.remove(listener);
    }

    /** How many malformed or error elements arrived. */
    public long protocolErrors() {
        return protocolErrors.get();
    }

    @Override
    public Optional<CanFrame> receive(Duration timeout) throws CanBusException {
        if (lostConnection != null && !closed) {
            throw new CanBusException(name + ": connection lost", lostConnection);
        }
        return receiver.take(timeout);
    }

    @Override
    public void setFilters(List<CanFilter> filters) {
        receiver.setFilters(filters);
    }

    @Override
    public void close() {
        closed = true;
        receiver.close();
        closeQuietly(socket);
    }

    private void readLoop() {
        try {
            Optional<String> element;
            while ((element = SocketcandProtocol.readElement(in)).isPresent()) {
                handle(element.get());
            }
            if (!closed) {
                lost(new CanBusException(name + ": connection closed by socketcand"));
            }
        } catch (IOException e) {
            if (!closed) {
                lost(new CanBusException(name + ": connection lost: " + e.getMessage(), e));
            }
        }
    }

    private void handle(String element) {
        try {
            String verb = SocketcandProtocol.words(element).get(0);
            switch (verb) {
                case "frame", "rtr" -> receiver.deliver(SocketcandProtocol.parseFrame(element));
                case "ok", "hi" -> { }
                case "error" -> report(new SocketcandProtocolException(element, name + ": socketcand reports an error"));
                default -> report(new SocketcandProtocolException(element, name + ": unexpected element"));
            }
        } catch (SocketcandProtocolException e) {
            report(e);
        }
    }

    private void report(CanBusException e) {
        protocolErrors.incrementAndGet();
        errorListeners.forEach(l -> l.accept(e));
    }

    private void lost(CanBusException e) {
        lostConnection = e;
        errorListeners.forEach(l -> l.accept(e));
        receiver.close();
    }

    private static void closeQuietly(Socket s) {
        try {
            s.close();
        } catch (IOException ignored) {
            // closing: nothing left to tell the caller
        }
    }

    @Override
    public String toString() {
        return name;
    }
}
