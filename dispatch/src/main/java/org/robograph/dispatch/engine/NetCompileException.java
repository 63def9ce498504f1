package org.robograph.dispatch.engine;

/** A net whose expressions do not compile; the message names the element. */
public final class NetCompileException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public NetCompileException(String message, Throwable cause) {
        super(message, cause);
    }
}
