package org.robograph.nets.expr;

/** An expression that does not compile: bad syntax or a construct the sandbox forbids. */
public final class ExpressionSyntaxException extends ExpressionException {
    private static final long serialVersionUID = 1L;
    private final int column;

    public ExpressionSyntaxException(String source, int column, String message, Throwable cause) {
        super(source, message, cause);
        this.column = column;
    }

    /** 1-based column inside the expression text. */
    public int column() {
        return column;
    }
}
