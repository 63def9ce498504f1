package org.robograph.dispatch.engine;

/** An instance that cannot be set up (a variable's initial value fails); the request is rejected. */
public final class InstanceSetupException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public InstanceSetupException(String message, Throwable cause) {
        super(message, cause);
    }
}
