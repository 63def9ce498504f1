package org.robograph.jipc.testutil;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;

import java.io.DataInputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.OutputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.nio.ByteBuffer;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.Optional;
import java.util.function.Predicate;

/** A blocking, hand-rolled protocol client, as an independent implementation would be: raw frames only. */
public final class RawClient implements AutoCloseable {
    private static final ObjectMapper JSON = new ObjectMapper();
    private final Socket socket;
    private final DataInputStream in;
    private final OutputStream out;

    public RawClient(int port) throws IOException {
        this(port, 0);
    }

    /** With a small {@code receiveBuffer} (bytes, 0 for the default) a client that stops reading fills up fast. */
    public RawClient(int port, int receiveBuffer) throws IOException {
        socket = new Socket();
        if (receiveBuffer > 0) {
            socket.setReceiveBufferSize(receiveBuffer);
        }
        socket.connect(new java.net.InetSocketAddress("127.0.0.1", port));
        socket.setTcpNoDelay(true);
        in = new DataInputStream(socket.getInputStream());
        out = socket.getOutputStream();
    }

    /** Connects and says hello; asserts the welcome. */
    public static RawClient hello(int port, String name) throws IOException {
        RawClient c = new RawClient(port);
        c.send("{\"op\":\"hello\",\"v\":1,\"name\":\"" + name + "\"}");
        JsonNode w = c.receive();
        if (!"welcome".equals(w.path("op").asText())) {
            throw new IllegalStateException("expected welcome, got " + w);
        }
        return c;
    }

    public void send(String json) throws IOException {
        sendBytes(json.getBytes(StandardCharsets.UTF_8));
    }

    public void sendBytes(byte[] body) throws IOException {
        ByteBuffer b = ByteBuffer.allocate(4 + body.length);
        b.putInt(body.length).put(body);
        out.write(b.array());
        out.flush();
    }

    /** Bytes exactly as given (no length prefix added). */
    public void sendRaw(byte[] bytes) throws IOException {
        out.write(bytes);
        out.flush();
    }

    /** The next frame, waiting at most 5 s. */
    public JsonNode receive() throws IOException {
        return receive(Duration.ofSeconds(5)).orElseThrow(() -> new AssertionError("no frame within 5 s"));
    }

    /** The next frame within {@code timeout}, or empty. */
    public Optional<JsonNode> receive(Duration timeout) throws IOException {
        socket.setSoTimeout((int) Math.max(1, timeout.toMillis()));
        try {
            int len = in.readInt();
            byte[] body = new byte[len];
            in.readFully(body);
            return Optional.of(JSON.readTree(body));
        } catch (SocketTimeoutException e) {
            return Optional.empty();
        }
    }

    /** The next frame with this op, skipping others (at most 5 s). */
    public JsonNode receive(String op) throws IOException {
        return receiveMatching(n -> op.equals(n.path("op").asText()));
    }

    public JsonNode receiveMatching(Predicate<JsonNode> p) throws IOException {
        long deadline = System.nanoTime() + Duration.ofSeconds(5).toNanos();
        while (System.nanoTime() < deadline) {
            Optional<JsonNode> n = receive(Duration.ofNanos(Math.max(1_000_000, deadline - System.nanoTime())));
            if (n.isPresent() && p.test(n.get())) {
                return n.get();
            }
        }
        throw new AssertionError("no matching frame within 5 s");
    }

    /** True when nothing arrives within {@code d} (used to assert non-delivery, after a positive barrier). */
    public boolean silentFor(Duration d) throws IOException {
        return receive(d).isEmpty();
    }

    /** Round trip through the broker: everything sent before was processed when this returns. */
    public void barrier() throws IOException {
        send("{\"op\":\"ping\",\"t\":\"barrier\"}");
        receiveMatching(n -> "pong".equals(n.path("op").asText()) && "barrier".equals(n.path("t").asText()));
    }

    /** True when the broker closed the connection within {@code timeout} (frames before the close are skipped). */
    public boolean closedByBroker(Duration timeout) throws IOException {
        long deadline = System.nanoTime() + timeout.toNanos();
        try {
            while (System.nanoTime() < deadline) {
                socket.setSoTimeout((int) Math.max(1, (deadline - System.nanoTime()) / 1_000_000));
                int len = in.readInt();
                in.skipNBytes(len);
            }
        } catch (EOFException e) {
            return true;
        } catch (SocketTimeoutException e) {
            return false;
        } catch (IOException e) {
            return true;
        }
        return false;
    }

    @Override
    public void close() throws IOException {
        socket.close();
    }
}
