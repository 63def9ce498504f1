package org.robograph.agent.can.socketcand;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.List;
import java.util.Optional;
import org.robograph.agent.can.CanFrame;

/**
 * The socketcand ASCII protocol (see linux-can/socketcand doc/protocol.md): elements are
 * {@code < word args... >}, not line based. Identifiers are hex; eight hex digits mean a 29-bit
 * identifier. Used in raw mode:
 * <pre>
 *   &lt; send can_id can_dlc [data]* &gt;           client to server, data bytes hex, space separated
 *   &lt; sendrtr can_id can_dlc &gt;
 *   &lt; frame can_id secs.usecs [data]* &gt;      server to client, data as one hex string or spaced bytes
 *   &lt; rtr can_id secs.usecs can_dlc &gt;
 * </pre>
 */
public final class SocketcandProtocol {
    /** Longest element accepted; socketcand's own buffer is of this order. */
    public static final int MAX_ELEMENT = 4096;

    private SocketcandProtocol() {
    }

    /** Reads the next {@code < ... >} element, skipping bytes between elements; empty at end of stream. */
    public static Optional<String> readElement(InputStream in) throws IOException {
        int c;
        do {
            c = in.read();
            if (c < 0) {
                return Optional.empty();
            }
        } while (c != '<');
        StringBuilder sb = new StringBuilder("<");
        while ((c = in.read()) >= 0) {
            sb.append((char) c);
            if (c == '>') {
                return Optional.of(sb.toString());
            }
            if (sb.length() > MAX_ELEMENT) {
                throw new SocketcandProtocolException(sb.substring(0, 40) + "...", "element longer than " + MAX_ELEMENT + " characters");
            }
        }
        return Optional.empty();
    }

    /** The words between the brackets: {@code < send 123 0 >} gives [send, 123, 0]. */
    public static List<String> words(String element) throws SocketcandProtocolException {
        String e = element.strip();
        if (!e.startsWith("<") || !e.endsWith(">")) {
            throw new SocketcandProtocolException(element, "not a socketcand element (must be '< ... >')");
        }
        String inner = e.substring(1, e.length() - 1).strip();
        if (inner.isEmpty()) {
            throw new SocketcandProtocolException(element, "empty element");
        }
        return Arrays.asList(inner.split("\\s+"));
    }

    public static String element(String... words) {
        return "< " + String.join(" ", words) + " >";
    }

    /** {@code < send ... >} or {@code < sendrtr ... >} for a frame. */
    public static String send(CanFrame frame) {
        List<String> w = new ArrayList<>();
        w.add(frame.remote() ? "sendrtr" : "send");
        w.add(id(frame));
        w.add(Integer.toString(frame.length()));
        for (byte b : frame.data()) {
            w.add(String.format("%02X", b & 0xFF));
        }
        return element(w.toArray(String[]::new));
    }

    /** {@code < frame ... >} or {@code < rtr ... >} for a received frame at {@code time}. */
    public static String frame(CanFrame frame, Instant time) {
        String ts = time.getEpochSecond() + "." + String.format("%06d", time.getNano() / 1000);
        if (frame.remote()) {
            return element("rtr", id(frame), ts, Integer.toString(frame.length()));
        }
        String data = HexFormat.of().withUpperCase().formatHex(frame.data());
        return data.isEmpty() ? element("frame", id(frame), ts) : element("frame", id(frame), ts, data);
    }

    /** Parses {@code < send id dlc data... >} or {@code < sendrtr id dlc >}. */
    public static CanFrame parseSend(String element) throws SocketcandProtocolException {
        List<String> w = words(element);
        boolean rtr = w.get(0).equals("sendrtr");
        if (!rtr && !w.get(0).equals("send")) {
            throw new SocketcandProtocolException(element, "expected a send command");
        }
        if (w.size() < 3) {
            throw new SocketcandProtocolException(element, "syntax error in send command: expected '< send can_id can_dlc [data]* >'");
        }
        int dlc = parseInt(element, w.get(2), 10, "can_dlc");
        if (dlc < 0 || dlc > 8) {
            throw new SocketcandProtocolException(element, "syntax error in send command: can_dlc " + dlc + " out of range 0..8");
        }
        if (rtr) {
            if (w.size() != 3) {
                throw new SocketcandProtocolException(element, "syntax error in sendrtr command: no data expected");
            }
            return build(element, w.get(1), true, dlc, new byte[0]);
        }
        if (w.size() != 3 + dlc) {
            throw new SocketcandProtocolException(element, "syntax error in send command: can_dlc " + dlc
                    + " but " + (w.size() - 3) + " data bytes");
        }
        byte[] data = new byte[dlc];
        for (int i = 0; i < dlc; i++) {
            int v = parseInt(element, w.get(3 + i), 16, "data byte " + i);
            if (v < 0 || v > 0xFF) {
                throw new SocketcandProtocolException(element, "syntax error in send command: data byte " + i + " is not one byte");
            }
            data[i] = (byte) v;
        }
        return build(element, w.get(1), false, dlc, data);
    }

    /** Parses {@code < frame id secs.usecs data >} (data one hex string or spaced bytes) or {@code < rtr id secs.usecs dlc >}. */
    public static CanFrame parseFrame(String element) throws SocketcandProtocolException {
        List<String> w = words(element);
        String verb = w.get(0);
        if (w.size() < 3 || !(verb.equals("frame") || verb.equals("rtr"))) {
            throw new SocketcandProtocolException(element, "expected '< frame can_id secs.usecs [data]* >'");
        }
        if (!w.get(2).matches("\\d+\\.\\d+")) {
            throw new SocketcandProtocolException(element, "bad timestamp '" + w.get(2) + "', expected secs.usecs");
        }
        if (verb.equals("rtr")) {
            int dlc = w.size() > 3 ? parseInt(element, w.get(3), 10, "can_dlc") : 0;
            if (dlc < 0 || dlc > 8 || w.size() > 4) {
                throw new SocketcandProtocolException(element, "bad rtr element");
            }
            return build(element, w.get(1), true, dlc, new byte[0]);
        }
        String hex = String.join("", w.subList(3, w.size()));
        if (hex.length() % 2 != 0 || hex.length() > 16 || !hex.matches("[0-9A-Fa-f]*")) {
            throw new SocketcandProtocolException(element, "bad frame data '" + hex + "', expected up to 8 hex bytes");
        }
        byte[] data = HexFormat.of().parseHex(hex);
        return build(element, w.get(1), false, data.length, data);
    }

    private static CanFrame build(String element, String idText, boolean rtr, int dlc, byte[] data)
            throws SocketcandProtocolException {
        int id = parseInt(element, idText, 16, "can_id");
        boolean extended = idText.length() == 8;
        if (!extended && idText.length() > 3 && id > CanFrame.MAX_STANDARD_ID) {
            extended = true;
        }
        try {
            return new CanFrame(id, extended, rtr, dlc, data);
        } catch (IllegalArgumentException e) {
            throw new SocketcandProtocolException(element, e.getMessage());
        }
    }

    private static int parseInt(String element, String text, int radix, String what) throws SocketcandProtocolException {
        try {
            return (int) Long.parseLong(text, radix);
        } catch (NumberFormatException e) {
            throw new SocketcandProtocolException(element, "syntax error: " + what + " '" + text + "' is not a "
                    + (radix == 16 ? "hex" : "decimal") + " number");
        }
    }

    private static String id(CanFrame f) {
        return f.extended() ? String.format("%08X", f.id()) : String.format("%03X", f.id());
    }

    static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }
}
