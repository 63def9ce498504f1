package org.robograph.nets.expr;

/** A static problem in an expression; {@code column} is 1-based inside the expression text. */
public record ExpressionProblem(int column, String message) {
}
