package org.robograph.jipc.client;

import java.util.Optional;

/**
 * A refusal or failure reported by the broker ({@code error} frame) or by the client itself. {@link #code()}
 * is the wire error code ({@code forbidden}, {@code no_receiver}, {@code invalid_data}...) or one of the
 * client's own ({@code disconnected}, {@code timeout}, {@code closed}, {@code outbox_full}).
 */
public class JipcException extends RuntimeException {
    /** The client lost its connection before the answer came. */
    public static final String DISCONNECTED = "disconnected";
    /** The client was closed. */
    public static final String CLOSED = "closed";

    private final String code;
    private final String ref;

    public JipcException(String code, String message, String ref) {
        super(code + ": " + message);
        this.code = code;
        this.ref = ref;
    }

    public String code() {
        return code;
    }

    /** The mid, qid, sid or op the error answers. */
    public Optional<String> ref() {
        return Optional.ofNullable(ref);
    }
}
