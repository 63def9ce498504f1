package org.robograph.jipc.protocol;

import java.util.Optional;

/**
 * A frame that breaks the protocol: carries the {@link ErrorCode error code} to answer with, a message
 * naming the problem, and the {@code ref} (op, mid, qid or sid) the error answers. Stack traces are not
 * captured: these are expected on hostile input and must stay cheap.
 */
public final class ProtocolException extends Exception {
    private final String code;
    private final String ref;

    public ProtocolException(String code, String message, String ref) {
        super(message, null, false, false);
        this.code = code;
        this.ref = ref;
    }

    public ProtocolException(String code, String message) {
        this(code, message, null);
    }

    public String code() {
        return code;
    }

    public Optional<String> ref() {
        return Optional.ofNullable(ref);
    }

    /** The error frame that answers this problem. */
    public ServerFrame.Error toFrame() {
        return new ServerFrame.Error(code, getMessage(), ref());
    }
}
