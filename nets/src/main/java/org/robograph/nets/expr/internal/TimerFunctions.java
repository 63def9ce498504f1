package org.robograph.nets.expr.internal;

import org.robograph.nets.expr.EvaluationContext;

/** {@code timer.running('n')}, {@code timer.elapsed('n')}, {@code timer.remaining('n')}. */
@ExposedToExpressions
public final class TimerFunctions {
    private final EvaluationContext context;

    TimerFunctions(EvaluationContext context) {
        this.context = context;
    }

    public boolean running(String name) {
        return context.timerRunning(name);
    }

    public double elapsed(String name) {
        return context.timerElapsed(name);
    }

    public double remaining(String name) {
        return context.timerRemaining(name);
    }
}
