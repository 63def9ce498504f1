package org.robograph.jipc.protocol;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.core.io.JsonStringEncoder;
import com.fasterxml.jackson.databind.ObjectMapper;
import io.netty.buffer.ByteBuf;

import java.nio.charset.StandardCharsets;

/** The one shared Jackson setup of the protocol, and small writers for the hot frames. */
public final class Json {
    /** Deepest nesting accepted in a frame; deeper input is a {@code bad_frame}. */
    public static final int MAX_DEPTH = 64;

    /** Shared factory: limited nesting and string sizes, safe for hostile input. */
    public static final JsonFactory FACTORY = JsonFactory.builder()
            .streamReadConstraints(StreamReadConstraints.builder()
                    .maxNestingDepth(MAX_DEPTH)
                    .maxStringLength(16 * 1024 * 1024)
                    .maxNumberLength(400)
                    .build())
            .build();

    /** Shared mapper for decoding {@code data} into maps and encoding maps into {@code data}. */
    public static final ObjectMapper MAPPER = new ObjectMapper(FACTORY);

    private Json() {
    }

    static void writeAscii(ByteBuf buf, byte[] constant) {
        buf.writeBytes(constant);
    }

    /** Writes a JSON string literal (quoted and escaped) as UTF-8. */
    public static void writeString(ByteBuf buf, String s) {
        int n = s.length();
        boolean plain = true;
        for (int i = 0; i < n; i++) {
            char c = s.charAt(i);
            if (c < 0x20 || c > 0x7e || c == '"' || c == '\\') {
                plain = false;
                break;
            }
        }
        buf.writeByte('"');
        if (plain) {
            buf.writeCharSequence(s, StandardCharsets.US_ASCII);
        } else {
            buf.writeBytes(JsonStringEncoder.getInstance().quoteAsUTF8(s));
        }
        buf.writeByte('"');
    }

    /** Writes a decimal long. */
    public static void writeLong(ByteBuf buf, long v) {
        if (v >= 0 && v < 10) {
            buf.writeByte('0' + (int) v);
            return;
        }
        buf.writeCharSequence(Long.toString(v), StandardCharsets.US_ASCII);
    }

    /** Writes an id as a JSON string or number, the way it was received. */
    public static void writeId(ByteBuf buf, Id id) {
        if (id.numeric()) {
            buf.writeCharSequence(id.text(), StandardCharsets.US_ASCII);
        } else {
            writeString(buf, id.text());
        }
    }

    static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }
}
