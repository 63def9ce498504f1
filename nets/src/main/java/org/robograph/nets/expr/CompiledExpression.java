package org.robograph.nets.expr;

import org.apache.commons.jexl3.JexlException;
import org.apache.commons.jexl3.JexlScript;
import org.robograph.nets.expr.internal.ContextAdapter;
import org.robograph.nets.expr.internal.StrictValues;

/** An expression compiled once; evaluate it as often as needed, from any thread. */
public final class CompiledExpression {
    private final String source;
    private final JexlScript script;

    CompiledExpression(String source, JexlScript script) {
        this.source = source;
        this.script = script;
    }

    public String source() {
        return source;
    }

    JexlScript script() {
        return script;
    }

    /**
     * The value of the expression: plain Java values as JSON would give them (Number, String, Boolean,
     * List, Map) or null. Throws {@link EvaluationException} naming what failed.
     */
    public Object evaluate(EvaluationContext context) {
        try {
            return StrictValues.unwrap(script.execute(new ContextAdapter(context)));
        } catch (JexlException e) {
            throw new EvaluationException(source, explain(e), e);
        } catch (StrictValues.MissingFieldException e) {
            throw new EvaluationException(source, e.getMessage(), e);
        } catch (ArithmeticException | ClassCastException | IndexOutOfBoundsException e) {
            throw new EvaluationException(source, "'" + source + "': " + e.getMessage(), e);
        }
    }

    /** Evaluates a guard: the value must be a boolean. */
    public boolean test(EvaluationContext context) {
        Object value = evaluate(context);
        if (value instanceof Boolean b) {
            return b;
        }
        throw new EvaluationException(source, "'" + source + "' is not a boolean but "
                + (value == null ? "null" : value.getClass().getSimpleName() + " " + value), null);
    }

    private String explain(JexlException e) {
        for (Throwable c = e; c != null; c = c.getCause()) {
            if (c instanceof StrictValues.MissingFieldException missing) {
                return missing.getMessage() + " in '" + source + "'";
            }
        }
        String detail = ExpressionEngine.describe(e);
        if (e instanceof JexlException.Variable v) {
            detail = "undefined name '" + v.getVariable() + "'";
        } else if (e instanceof JexlException.Method) {
            detail = "no such function or method (or not allowed): " + detail;
        } else if (e instanceof JexlException.Property p) {
            detail = "cannot read property '" + p.getProperty() + "'" + (p.getCause() == null ? "" : ": " + p.getCause().getMessage());
        }
        return detail + " in '" + source + "'";
    }

    @Override
    public String toString() {
        return source;
    }
}
