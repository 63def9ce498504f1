package org.robograph.nets.expr.internal;

import java.util.Collection;
import java.util.Map;
import org.robograph.nets.expr.EvaluationContext;

/**
 * Functions callable without a namespace: {@code last(type[, from])} and the math functions. Every
 * public method here is part of the net language (documented in docs/net-format.md).
 */
@ExposedToExpressions
public final class Functions {
    private final EvaluationContext context;

    Functions(EvaluationContext context) {
        this.context = context;
    }

    /** Latest payload of {@code type} within the instance's scope, or null before the first. */
    public Object last(String type) {
        return StrictValues.wrap("last('" + type + "')", context.last(type, null).orElse(null));
    }

    public Object last(String type, String fromPattern) {
        return StrictValues.wrap("last('" + type + "', '" + fromPattern + "')",
                context.last(type, fromPattern).orElse(null));
    }

    public double abs(Number x) {
        return Math.abs(x.doubleValue());
    }

    public double min(Number a, Number b) {
        return Math.min(a.doubleValue(), b.doubleValue());
    }

    public double max(Number a, Number b) {
        return Math.max(a.doubleValue(), b.doubleValue());
    }

    public double sqrt(Number x) {
        return Math.sqrt(x.doubleValue());
    }

    public double pow(Number x, Number y) {
        return Math.pow(x.doubleValue(), y.doubleValue());
    }

    public long floor(Number x) {
        return (long) Math.floor(x.doubleValue());
    }

    public long ceil(Number x) {
        return (long) Math.ceil(x.doubleValue());
    }

    public long round(Number x) {
        return Math.round(x.doubleValue());
    }

    public double sin(Number x) {
        return Math.sin(x.doubleValue());
    }

    public double cos(Number x) {
        return Math.cos(x.doubleValue());
    }

    public double atan2(Number y, Number x) {
        return Math.atan2(y.doubleValue(), x.doubleValue());
    }

    public double hypot(Number x, Number y) {
        return Math.hypot(x.doubleValue(), y.doubleValue());
    }

    /** Euclidean distance between (x1, y1) and (x2, y2). */
    public double distance(Number x1, Number y1, Number x2, Number y2) {
        return Math.hypot(x2.doubleValue() - x1.doubleValue(), y2.doubleValue() - y1.doubleValue());
    }

    /** Whether a map (a message, {@code vars}...) has a field: the strict way to test an optional field. */
    public boolean has(Map<?, ?> map, String field) {
        return map.containsKey(field);
    }

    public int count(Collection<?> items) {
        return items.size();
    }
}
