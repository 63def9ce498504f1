package org.robograph.nets.expr;

/** Base of the expression failures; the message names the problem in the user's terms. */
public abstract class ExpressionException extends RuntimeException {
    private static final long serialVersionUID = 1L;
    private final String source;

    protected ExpressionException(String source, String message, Throwable cause) {
        super(message, cause);
        this.source = source;
    }

    /** The expression text that failed. */
    public String source() {
        return source;
    }
}
