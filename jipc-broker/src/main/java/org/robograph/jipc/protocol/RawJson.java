package org.robograph.jipc.protocol;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * A JSON value kept as its UTF-8 bytes, so the broker forwards {@code data} without decoding it.
 * The bytes are owned by this value and must not be changed.
 */
public final class RawJson {
    /** The empty object {@code {}}. */
    public static final RawJson EMPTY_OBJECT = new RawJson("{}".getBytes(StandardCharsets.UTF_8));

    private final byte[] bytes;

    private RawJson(byte[] bytes) {
        this.bytes = bytes;
    }

    /** Wraps bytes that already hold one valid JSON value (not copied). */
    public static RawJson wrap(byte[] utf8) {
        return new RawJson(utf8);
    }

    /** Wraps the JSON text of one value. */
    public static RawJson of(String json) {
        return new RawJson(json.getBytes(StandardCharsets.UTF_8));
    }

    /** The bytes, not copied: do not modify. */
    public byte[] bytes() {
        return bytes;
    }

    public int length() {
        return bytes.length;
    }

    /** True when the value is a JSON object. */
    public boolean isObject() {
        return bytes.length > 0 && bytes[0] == '{';
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof RawJson r && Arrays.equals(bytes, r.bytes);
    }

    @Override
    public int hashCode() {
        return Arrays.hashCode(bytes);
    }

    @Override
    public String toString() {
        return new String(bytes, StandardCharsets.UTF_8);
    }
}
