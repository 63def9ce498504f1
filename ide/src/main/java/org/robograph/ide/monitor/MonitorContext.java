package org.robograph.ide.monitor;

import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.bus.NamePattern;
import org.robograph.nets.expr.EvaluationContext;

/**
 * What a guard sees, rebuilt in the monitor for "why isn't it firing?": the instance's params and vars,
 * {@code globals.robot}, the last message of the trigger's type as {@code msg}, {@code last(...)} from the
 * messages the monitor saw, the dispatcher's clock and the timers of the last snapshot. Expressions are
 * evaluated by the sandboxed {@code ExpressionEngine}, never outside it.
 */
final class MonitorContext implements EvaluationContext {
    private final MonitoredInstance instance;
    private final Optional<SeenMessage> msg;
    private final SeenMessages seen;
    private final long wallMs;

    MonitorContext(MonitoredInstance instance, Optional<SeenMessage> msg, SeenMessages seen, long wallMs) {
        this.instance = instance;
        this.msg = msg;
        this.seen = seen;
        this.wallMs = wallMs;
    }

    @Override
    public Map<String, Object> params() {
        return instance.params();
    }

    @Override
    public Map<String, Object> vars() {
        return instance.vars();
    }

    @Override
    public Map<String, Object> globals() {
        String d = instance.dispatcher();
        int slash = d.indexOf('/');
        return slash < 0 ? Map.of() : Map.of("robot", d.substring(0, slash));
    }

    @Override
    public Optional<Object> msg() {
        return msg.map(SeenMessage::fields);
    }

    @Override
    public Optional<String> sender() {
        return msg.map(SeenMessage::from);
    }

    @Override
    public double now() {
        return instance.clockAt(wallMs);
    }

    @Override
    public Optional<Object> last(String type, String fromPattern) {
        String pattern = fromPattern == null ? NamePattern.namespaceOf(instance.dispatcher()) : fromPattern;
        return seen.latest(type, pattern).map(SeenMessage::fields);
    }

    @Override
    public boolean timerRunning(String name) {
        return instance.timerRemaining(name, wallMs).map(r -> r > 0).orElse(false);
    }

    @Override
    public double timerElapsed(String name) {
        return 0;
    }

    @Override
    public double timerRemaining(String name) {
        return instance.timerRemaining(name, wallMs).orElse(0.0);
    }
}
