package org.robograph.nets.expr;

/** An expression that failed while evaluating: a missing field, arithmetic on null, a refused call. */
public final class EvaluationException extends ExpressionException {
    private static final long serialVersionUID = 1L;

    public EvaluationException(String source, String message, Throwable cause) {
        super(source, message, cause);
    }
}
