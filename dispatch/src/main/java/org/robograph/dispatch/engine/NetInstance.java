package org.robograph.dispatch.engine;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.Set;
import org.robograph.dispatch.bus.BusMessage;
import org.robograph.dispatch.bus.NamePattern;
import org.robograph.nets.expr.CompiledExpression;
import org.robograph.nets.expr.EvaluationContext;
import org.robograph.nets.expr.ExpressionException;
import org.robograph.nets.model.Marking;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

/**
 * One running task (NET-FORMAT.md "Execution"): marking, variables, timers and the messages seen for
 * {@code last(...)}. Only {@link #start()}, {@link #step(Event)}, {@link #suspend()}, {@link #resume()}
 * and {@link #cancel(String)} move it, all on the dispatcher thread. A failing guard or action ends
 * this instance with status {@code error} naming the element; it never throws to the caller.
 */
public final class NetInstance implements EvaluationContext {
    /** Firings allowed in one settle; one more is a livelock. */
    public static final int SETTLE_LIMIT = 10_000;

    private final String id;
    private final CompiledNet net;
    private final TaskInfo task;
    private final InstanceHost host;
    private final Map<String, Object> params;
    private final Map<String, Object> vars = new LinkedHashMap<>();
    private final Map<String, Timer> timers = new LinkedHashMap<>();
    private final Map<String, List<Seen>> seen = new LinkedHashMap<>();
    private final long[] marking;
    private final long[] candidates;
    private Set<String> changedVars;
    private int[] stepBuffer = new int[0];
    private InstanceState state = InstanceState.QUEUED;
    private EndStatus endStatus;
    private String error;
    private Object msg;
    private String sender;
    private long seenSeq;

    /**
     * A queued instance with checked parameters; variables get their initial values now (in declaration
     * order, {@code params} and earlier variables in scope). Throws {@link InstanceSetupException} when an
     * initial value fails.
     */
    public NetInstance(String id, CompiledNet net, TaskInfo task, Map<String, Object> params, InstanceHost host) {
        this.id = Objects.requireNonNull(id, "id");
        this.net = net;
        this.task = task;
        this.host = host;
        this.params = Collections.unmodifiableMap(new LinkedHashMap<>(params));
        this.marking = new long[net.rule.words()];
        this.candidates = new long[(net.immediateOrder.length + 63) >>> 6];
        List<Variable> declared = net.net.variables();
        for (int v = 0; v < declared.size(); v++) {
            Variable var = declared.get(v);
            CompiledExpression init = net.variableInitials[v];
            Object value = null;
            if (init != null) {
                try {
                    value = init.evaluate(this);
                } catch (ExpressionException e) {
                    throw new InstanceSetupException("variable '" + var.name() + "': " + e.getMessage(), e);
                }
                if (!var.type().accepts(value)) {
                    throw new InstanceSetupException("variable '" + var.name() + "': initial value " + value
                            + " is not a " + var.type().xmlName(), null);
                }
            }
            vars.put(var.name(), value);
        }
    }

    /** Restores a journalled instance: marking and variables as saved; call {@link #resumeRestored} to run it. */
    public static NetInstance restore(String id, CompiledNet net, TaskInfo task, Map<String, Object> params,
                                      Map<String, Object> vars, long[] marking, InstanceHost host) {
        NetInstance i = new NetInstance(id, net, task, params, host);
        i.vars.putAll(vars);
        System.arraycopy(marking, 0, i.marking, 0, i.marking.length);
        return i;
    }

    public String id() {
        return id;
    }

    public CompiledNet compiledNet() {
        return net;
    }

    public PetriNet net() {
        return net.net;
    }

    public TaskInfo task() {
        return task;
    }

    public InstanceState state() {
        return state;
    }

    public boolean isEnded() {
        return state == InstanceState.ENDED;
    }

    public Optional<EndStatus> endStatus() {
        return Optional.ofNullable(endStatus);
    }

    public Optional<String> error() {
        return Optional.ofNullable(error);
    }

    /** {@code vars.return} when the net declares it. */
    public Optional<Object> result() {
        return net.hasReturn ? Optional.ofNullable(vars.get(Variable.RETURN)) : Optional.empty();
    }

    public Marking marking() {
        return Marking.fromWords(net.rule.placeCount(), marking);
    }

    /** Marked place ids, sorted. */
    public List<String> markedPlaces() {
        List<String> out = new ArrayList<>(net.rule.describe(marking()));
        Collections.sort(out);
        return out;
    }

    /** Variable names changed since the last call, with their values now. */
    public Map<String, Object> takeChangedVars() {
        if (changedVars == null || changedVars.isEmpty()) {
            return Map.of();
        }
        Map<String, Object> out = new LinkedHashMap<>();
        for (String v : changedVars) {
            out.put(v, vars.get(v));
        }
        changedVars.clear();
        return out;
    }

    /** Remaining seconds of each running (or paused) timer, for the journal and snapshots. */
    public Map<String, Double> timerRemainingAll() {
        Map<String, Double> out = new LinkedHashMap<>();
        timers.forEach((n, t) -> out.put(n, t.remaining(host.now(), state == InstanceState.SUSPENDED)));
        return out;
    }

    // ---- life cycle ----

    /** Clause 3: mark the initial places, run their entry actions, settle, check the end. */
    public void start() {
        requireState(InstanceState.QUEUED);
        state = InstanceState.RUNNING;
        long[] init = net.rule.initialMarking().toWords();
        System.arraycopy(init, 0, marking, 0, marking.length);
        host.changed(this, StatusKind.STARTED, -1);
        try {
            runMarkedEntryActions();
            settle();
        } catch (Failure f) {
            fail(f.getMessage());
            return;
        }
        checkEnd();
    }

    /** Runs a journalled instance again: timers continue with their saved remaining time, entry actions re-run. */
    public void resumeRestored(Map<String, Double> timerRemaining) {
        requireState(InstanceState.QUEUED);
        state = InstanceState.SUSPENDED;
        timerRemaining.forEach((n, r) -> {
            Timer t = new Timer(Math.max(0, r), host.now());
            t.paused = true;
            timers.put(n, t);
        });
        resume();
    }

    /** A journalled instance that was suspended: stays suspended with its timers paused. */
    public void restoreSuspended(Map<String, Double> timerRemaining) {
        requireState(InstanceState.QUEUED);
        state = InstanceState.SUSPENDED;
        timerRemaining.forEach((n, r) -> {
            Timer t = new Timer(Math.max(0, r), host.now());
            t.paused = true;
            timers.put(n, t);
        });
    }

    /** Clause 4 then 5 and 6: handle one event. Ignored unless running. */
    public void step(Event event) {
        if (state != InstanceState.RUNNING) {
            return;
        }
        try {
            if (event instanceof Event.Message m) {
                handleMessage(m);
            } else if (event instanceof Event.TimerExpired te) {
                handleTimer(te.name());
            }
            settle();
        } catch (Failure f) {
            fail(f.getMessage());
            return;
        } finally {
            msg = null;
            sender = null;
        }
        checkEnd();
    }

    /** Preempted: ignore events, pause timers. */
    public void suspend() {
        requireState(InstanceState.RUNNING);
        double now = host.now();
        for (Timer t : timers.values()) {
            t.pause(now);
        }
        state = InstanceState.SUSPENDED;
    }

    /** Timers continue with their remaining time, then the entry actions of the marked places run again. */
    public void resume() {
        requireState(InstanceState.SUSPENDED);
        state = InstanceState.RUNNING;
        host.changed(this, StatusKind.RESUMED, -1);
        for (Map.Entry<String, Timer> e : timers.entrySet()) {
            schedule(e.getKey(), e.getValue(), e.getValue().remaining);
        }
        try {
            runMarkedEntryActions();
            settle();
        } catch (Failure f) {
            fail(f.getMessage());
            return;
        }
        checkEnd();
    }

    /** Ends the instance with status {@code cancelled}. */
    public void cancel(String reason) {
        if (state == InstanceState.ENDED) {
            return;
        }
        end(EndStatus.CANCELLED, reason);
    }

    /** Whether a timer expiry scheduled with {@code token} is still the current one for {@code name}. */
    public boolean isCurrentTimer(String name, Object token) {
        return timers.get(name) == token;
    }

    // ---- steps ----

    private void handleMessage(Event.Message m) {
        BusMessage message = m.message();
        String type = message.type();
        if (net.lastTypes.contains(type)) {
            remember(type, message, m.inScope());
        }
        int[] cands = net.byMessageType.get(type);
        if (cands == null) {
            return;
        }
        // the candidates are the transitions enabled when the step begins; a firing may disable later ones
        int n = 0;
        int[] taken = stepCandidates(cands.length);
        for (int t : cands) {
            if (!net.rule.isEnabled(marking, t)) {
                continue;
            }
            Trigger.OnMessage trig = (Trigger.OnMessage) net.transitions[t].source.trigger().get();
            if (trig.from().map(p -> NamePattern.matches(p, message.from())).orElse(m.inScope())) {
                taken[n++] = t;
            }
        }
        if (n == 0) {
            return;
        }
        msg = message.data();
        sender = message.from();
        for (int k = 0; k < n; k++) {
            if (net.rule.isEnabled(marking, taken[k])) {
                tryFire(taken[k]);
            }
        }
    }

    private int[] stepCandidates(int size) {
        if (stepBuffer.length < size) {
            stepBuffer = new int[size];
        }
        return stepBuffer;
    }

    private void handleTimer(String name) {
        timers.remove(name);
        int[] cands = net.byTimer.get(name);
        if (cands == null) {
            return;
        }
        int n = 0;
        int[] taken = stepCandidates(cands.length);
        for (int t : cands) {
            if (net.rule.isEnabled(marking, t)) {
                taken[n++] = t;
            }
        }
        for (int k = 0; k < n; k++) {
            if (net.rule.isEnabled(marking, taken[k])) {
                tryFire(taken[k]);
            }
        }
    }

    /** Guard evaluated now, with the variables as earlier firings left them. */
    private boolean tryFire(int t) {
        CompiledNet.CTransition ct = net.transitions[t];
        if (ct.guard != null) {
            boolean holds;
            try {
                holds = ct.guard.test(this);
            } catch (ExpressionException e) {
                throw new Failure(ct.element + ": guard: " + e.getMessage());
            }
            if (!holds) {
                return false;
            }
        }
        fire(ct);
        return true;
    }

    private void fire(CompiledNet.CTransition ct) {
        net.rule.fireInPlace(marking, ct.index);
        host.changed(this, StatusKind.FIRED, ct.index);
        runOps(ct.actions);
        Object savedMsg = msg;
        String savedSender = sender;
        msg = null;
        sender = null;
        for (int p : ct.entered) {
            runOps(net.placeActions[p]);
        }
        msg = savedMsg;
        sender = savedSender;
    }

    /** Clause 5: fire the first enabled immediate transition whose guard holds, re-scanning from the top. */
    private void settle() {
        if (net.immediateOrder.length == 0) {
            return;
        }
        Object savedMsg = msg;
        String savedSender = sender;
        msg = null;
        sender = null;
        try {
            int fired = 0;
            while (true) {
                int next = nextImmediate();
                if (next < 0) {
                    return;
                }
                if (fired == SETTLE_LIMIT) {
                    throw new Failure("livelock: more than " + SETTLE_LIMIT + " firings in one settle (at "
                            + net.transitions[next].element + ")");
                }
                fire(net.transitions[next]);
                fired++;
            }
        } finally {
            msg = savedMsg;
            sender = savedSender;
        }
    }

    /** The first immediate (in firing order) that is enabled and whose guard holds; -1 if none. */
    private int nextImmediate() {
        long[] c = candidates;
        Arrays.fill(c, 0);
        for (int pos : net.immediateSources) {
            c[pos >>> 6] |= 1L << pos;
        }
        for (int w = 0; w < marking.length; w++) {
            long bits = marking[w];
            while (bits != 0) {
                int p = (w << 6) + Long.numberOfTrailingZeros(bits);
                bits &= bits - 1;
                for (int pos : net.immediatesByInput[p]) {
                    c[pos >>> 6] |= 1L << pos;
                }
            }
        }
        for (int w = 0; w < c.length; w++) {
            long bits = c[w];
            while (bits != 0) {
                int pos = (w << 6) + Long.numberOfTrailingZeros(bits);
                bits &= bits - 1;
                int t = net.immediateOrder[pos];
                if (net.rule.isEnabled(marking, t)) {
                    CompiledNet.CTransition ct = net.transitions[t];
                    if (ct.guard == null) {
                        return t;
                    }
                    boolean holds;
                    try {
                        holds = ct.guard.test(this);
                    } catch (ExpressionException e) {
                        throw new Failure(ct.element + ": guard: " + e.getMessage());
                    }
                    if (holds) {
                        return t;
                    }
                }
            }
        }
        return -1;
    }

    private void runMarkedEntryActions() {
        for (int w = 0; w < marking.length; w++) {
            long bits = marking[w];
            while (bits != 0) {
                int p = (w << 6) + Long.numberOfTrailingZeros(bits);
                bits &= bits - 1;
                runOps(net.placeActions[p]);
            }
        }
    }

    private void checkEnd() {
        if (state == InstanceState.RUNNING && net.rule.isEnded(marking)) {
            end(EndStatus.OK, null);
        }
    }

    private void fail(String message) {
        end(EndStatus.ERROR, message);
    }

    private void end(EndStatus status, String message) {
        for (Timer t : timers.values()) {
            t.cancel();
        }
        timers.clear();
        endStatus = status;
        error = message;
        state = InstanceState.ENDED;
    }

    // ---- actions ----

    private void runOps(List<CompiledNet.Op> ops) {
        for (int i = 0, n = ops.size(); i < n; i++) {
            CompiledNet.Op op = ops.get(i);
            try {
                runOp(op);
            } catch (ExpressionException e) {
                throw new Failure(op.element() + ": " + e.getMessage());
            } catch (Failure f) {
                throw f;
            } catch (RuntimeException e) {
                throw new Failure(op.element() + ": " + e);
            }
        }
    }

    private void runOp(CompiledNet.Op op) {
        if (op instanceof CompiledNet.Op.Publish p) {
            Map<String, Object> data;
            if (p.data() != null) {
                Object d = p.data().evaluate(this);
                if (!(d instanceof Map<?, ?> map)) {
                    throw new Failure(p.element() + ": data is not a map but " + d);
                }
                data = copyMap(map);
            } else {
                data = new LinkedHashMap<>();
                for (int f = 0; f < p.fields().length; f++) {
                    data.put(p.fieldNames()[f], p.fields()[f].evaluate(this));
                }
            }
            Optional<String> to = p.to() == null ? Optional.empty() : Optional.of(asString(p.element() + ": to", p.to().evaluate(this)));
            host.publish(this, p.type(), data, to);
        } else if (op instanceof CompiledNet.Op.Set s) {
            Object value = s.value().evaluate(this);
            Optional<ValueType> type = net.net.variable(s.variable()).map(Variable::type);
            if (type.isEmpty()) {
                throw new Failure(s.element() + ": undeclared variable");
            }
            if (!type.get().accepts(value)) {
                throw new Failure(s.element() + ": " + value + " is not a " + type.get().xmlName());
            }
            vars.put(s.variable(), value);
            if (changedVars == null) {
                changedVars = new LinkedHashSet<>();
            }
            changedVars.add(s.variable());
        } else if (op instanceof CompiledNet.Op.StartTimer st) {
            Object v = st.seconds().evaluate(this);
            if (!(v instanceof Number n) || Double.isNaN(n.doubleValue())) {
                throw new Failure(st.element() + ": seconds is not a number but " + v);
            }
            double seconds = Math.max(0, n.doubleValue());
            Timer old = timers.remove(st.name());
            if (old != null) {
                old.cancel();
            }
            Timer t = new Timer(seconds, host.now());
            timers.put(st.name(), t);
            schedule(st.name(), t, seconds);
        } else if (op instanceof CompiledNet.Op.StopTimer st) {
            Timer old = timers.remove(st.name());
            if (old != null) {
                old.cancel();
            }
        } else if (op instanceof CompiledNet.Op.Run r) {
            Optional<String> childId = r.id() == null ? Optional.empty() : Optional.of(asString(r.element() + ": id", r.id().evaluate(this)));
            Optional<String> to = r.to() == null ? Optional.empty() : Optional.of(asString(r.element() + ": to", r.to().evaluate(this)));
            int priority = 0;
            if (r.priority() != null) {
                Object v = r.priority().evaluate(this);
                if (!ValueType.INTEGER.accepts(v)) {
                    throw new Failure(r.element() + ": priority is not an integer but " + v);
                }
                priority = ((Number) v).intValue();
            }
            Map<String, Object> args = new LinkedHashMap<>();
            for (int a = 0; a < r.args().length; a++) {
                args.put(r.argNames()[a], r.args()[a].evaluate(this));
            }
            host.run(this, r.net(), childId, to, r.mode(), priority, args);
        } else if (op instanceof CompiledNet.Op.Cancel c) {
            host.cancel(this, asString(c.element() + ": id", c.id().evaluate(this)));
        } else if (op instanceof CompiledNet.Op.Log l) {
            Object v = l.message().evaluate(this);
            host.log(this, String.valueOf(v));
        }
    }

    private void schedule(String name, Timer t, double seconds) {
        t.startRunning(host.now(), seconds);
        t.handle = host.schedule(Math.round(seconds * 1e9), () -> host.timerDue(this, name, t));
    }

    private static String asString(String element, Object v) {
        if (v instanceof CharSequence s) {
            return s.toString();
        }
        throw new Failure(element + " is not a string but " + v);
    }

    @SuppressWarnings("unchecked")
    private static Map<String, Object> copyMap(Map<?, ?> map) {
        Map<String, Object> out = new LinkedHashMap<>();
        map.forEach((k, v) -> out.put(String.valueOf(k), v));
        return out;
    }

    private void remember(String type, BusMessage m, boolean inScope) {
        List<Seen> list = seen.computeIfAbsent(type, k -> new ArrayList<>(2));
        list.removeIf(s -> s.sender.equals(m.from()) && s.inScope == inScope);
        list.add(new Seen(m.from(), inScope, m.data(), seenSeq++));
    }

    private void requireState(InstanceState expected) {
        if (state != expected) {
            throw new IllegalStateException("instance '" + id + "' is " + state + ", not " + expected);
        }
    }

    // ---- EvaluationContext ----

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
        return host.globals();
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
        return host.now();
    }

    @Override
    public Optional<Object> last(String type, String fromPattern) {
        List<Seen> list = seen.get(type);
        if (list == null) {
            return Optional.empty();
        }
        for (int i = list.size() - 1; i >= 0; i--) {
            Seen s = list.get(i);
            if (fromPattern == null ? s.inScope : NamePattern.matches(fromPattern, s.sender)) {
                return Optional.ofNullable(s.payload);
            }
        }
        return Optional.empty();
    }

    @Override
    public boolean timerRunning(String name) {
        return timers.containsKey(name);
    }

    @Override
    public double timerElapsed(String name) {
        Timer t = timers.get(name);
        return t == null ? 0 : t.duration - t.remaining(host.now(), t.paused);
    }

    @Override
    public double timerRemaining(String name) {
        Timer t = timers.get(name);
        return t == null ? 0 : t.remaining(host.now(), t.paused);
    }

    private record Seen(String sender, boolean inScope, Object payload, long seq) {
    }

    /** A running or paused timer; its identity is the token that tells a stale expiry. */
    static final class Timer {
        final double duration;
        double dueAt;
        double remaining;
        boolean paused;
        Scheduler.Cancellable handle;

        Timer(double duration, double now) {
            this.duration = duration;
            this.dueAt = now + duration;
            this.remaining = duration;
        }

        void startRunning(double now, double seconds) {
            dueAt = now + seconds;
            remaining = seconds;
            paused = false;
        }

        double remaining(double now, boolean asPaused) {
            return asPaused || paused ? remaining : Math.max(0, dueAt - now);
        }

        void pause(double now) {
            remaining = Math.max(0, dueAt - now);
            paused = true;
            cancel();
        }

        void cancel() {
            if (handle != null) {
                handle.cancel();
                handle = null;
            }
        }
    }

    /** Internal: a guard or action failed; the message names the element. */
    private static final class Failure extends RuntimeException {
        private static final long serialVersionUID = 1L;

        Failure(String message) {
            super(message, null, false, false);
        }
    }
}
