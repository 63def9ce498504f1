package org.robograph.dispatch.runner;

/** Input the runner cannot use (exit code 2); the message says where and what. */
public final class InvalidInputException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public InvalidInputException(String message) {
        super(message);
    }
}
