package org.robograph.nets.expr.internal;

import java.util.Set;
import org.apache.commons.jexl3.JexlContext;
import org.robograph.nets.expr.EvaluationContext;
import org.robograph.nets.expr.ExpressionEngine;

/** Presents an {@link EvaluationContext} to JEXL: the scope names as variables, functions unqualified. */
public final class ContextAdapter implements JexlContext, JexlContext.NamespaceResolver {
    private static final Set<String> NAMES = ExpressionEngine.SCOPE_NAMES;
    private final EvaluationContext context;

    public ContextAdapter(EvaluationContext context) {
        this.context = context;
    }

    @Override
    public Object get(String name) {
        return switch (name) {
            case "params" -> StrictValues.wrap("params", context.params());
            case "vars" -> StrictValues.wrap("vars", context.vars());
            case "globals" -> StrictValues.wrap("globals", context.globals());
            case "msg" -> StrictValues.wrap("msg", context.msg().orElse(null));
            case "sender" -> context.sender().orElse(null);
            case "now" -> context.now();
            case "timer" -> new TimerFunctions(context);
            default -> null;
        };
    }

    @Override
    public boolean has(String name) {
        return NAMES.contains(name);
    }

    @Override
    public void set(String name, Object value) {
        throw new UnsupportedOperationException("expressions cannot assign '" + name + "'");
    }

    @Override
    public Object resolveNamespace(String name) {
        if (name == null) {
            return new Functions(context);
        }
        if (name.equals("host")) {
            return context.hostFunctions().orElse(null);
        }
        return null;
    }
}
