package org.robograph.nets.expr;

import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

/** A context from plain maps, for tests, validation dry runs and tools. Timers are never running. */
public final class SimpleEvaluationContext implements EvaluationContext {
    private final Map<String, Object> params = new LinkedHashMap<>();
    private final Map<String, Object> vars = new LinkedHashMap<>();
    private final Map<String, Object> globals = new LinkedHashMap<>();
    private final Map<String, Object> lastByType = new HashMap<>();
    private Object msg;
    private String sender;
    private double now;

    public SimpleEvaluationContext param(String name, Object value) {
        params.put(name, value);
        return this;
    }

    public SimpleEvaluationContext var(String name, Object value) {
        vars.put(name, value);
        return this;
    }

    public SimpleEvaluationContext global(String name, Object value) {
        globals.put(name, value);
        return this;
    }

    public SimpleEvaluationContext msg(Object payload, String from) {
        this.msg = payload;
        this.sender = from;
        return this;
    }

    public SimpleEvaluationContext seen(String type, Object payload) {
        lastByType.put(type, payload);
        return this;
    }

    public SimpleEvaluationContext now(double seconds) {
        this.now = seconds;
        return this;
    }

    @Override
    public Map<String, Object> params() {
        return params;
    }

    @Override
    public Map<String, Object> vars() {
        return vars;
    }

    @Override
    public Map<String, Object> globals() {
        return globals;
    }

    @Override
    public Optional<Object> msg() {
        return Optional.ofNullable(msg);
    }

    @Override
    public Optional<String> sender() {
        return Optional.ofNullable(sender);
    }

    @Override
    public double now() {
        return now;
    }

    @Override
    public Optional<Object> last(String type, String fromPattern) {
        return Optional.ofNullable(lastByType.get(type));
    }

    @Override
    public boolean timerRunning(String name) {
        return false;
    }

    @Override
    public double timerElapsed(String name) {
        return 0;
    }

    @Override
    public double timerRemaining(String name) {
        return 0;
    }
}
