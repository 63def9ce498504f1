package org.robograph.nets.analysis;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.BooleanSupplier;
import java.util.function.Function;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;

/**
 * Explores a net's reachability graph and answers the questions of {@link AnalysisReport}. Binary
 * analysis runs the dispatcher's own {@link FiringRule}; P/T analysis runs ordinary place/transition
 * semantics. Guards and triggers are never evaluated: every enabled transition may fire.
 */
public final class Analyzer {
    /** Most deadlock witnesses listed (all are counted). */
    public static final int MAX_WITNESSES = 10;

    /**
     * @param library   resolves the nets that {@code <run net=...>} actions call, for checking their arguments
     *                  and the results their callers expect; empty to skip that check
     * @param cancelled asked every few thousand states (as is the thread's interrupt flag, which is left
     *                  set): once it answers true the exploration stops with an incomplete result whose stop
     *                  reason is {@value #CANCELLED}
     * @param threads   threads exploring the state space (the calling one and helpers); the result is the
     *                  same for any number
     */
    public record Options(Limits limits, int maxInvariantRows, Optional<Function<String, Optional<PetriNet>>> library,
                          BooleanSupplier cancelled, int threads) {
        public Options {
            java.util.Objects.requireNonNull(limits, "limits");
            java.util.Objects.requireNonNull(library, "library");
            java.util.Objects.requireNonNull(cancelled, "cancelled");
            if (threads < 1) {
                throw new IllegalArgumentException("threads must be at least 1: " + threads);
            }
        }

        /** Options that are never cancelled (except by interrupting the analysing thread), on every processor. */
        public Options(Limits limits, int maxInvariantRows, Optional<Function<String, Optional<PetriNet>>> library) {
            this(limits, maxInvariantRows, library, () -> false, defaultThreads());
        }

        /** One exploring thread per processor the JVM may use, at most {@link Analyzer#MAX_DEFAULT_THREADS}. */
        public static int defaultThreads() {
            return Math.max(1, Math.min(MAX_DEFAULT_THREADS, Runtime.getRuntime().availableProcessors()));
        }

        public static Options defaults() {
            return new Options(Limits.DEFAULT, Invariants.DEFAULT_MAX_ROWS, Optional.empty());
        }

        public Options withLimits(Limits l) {
            return new Options(l, maxInvariantRows, library, cancelled, threads);
        }

        public Options withLibrary(Function<String, Optional<PetriNet>> resolver) {
            return new Options(limits, maxInvariantRows, Optional.of(resolver), cancelled, threads);
        }

        /** Stops the analysis once {@code test} answers true, e.g. {@code flag::get} of an AtomicBoolean. */
        public Options withCancel(BooleanSupplier test) {
            return new Options(limits, maxInvariantRows, library, test, threads);
        }

        public Options withThreads(int n) {
            return new Options(limits, maxInvariantRows, library, cancelled, n);
        }
    }

    /** The most exploring threads {@link Options#defaultThreads} picks: one thread numbers states, the rest help. */
    public static final int MAX_DEFAULT_THREADS = 4;

    /** The stop reason of a cancelled analysis; see {@link AnalysisReport#cancelled()}. */
    public static final String CANCELLED = StateSpace.CANCELLED;

    private Analyzer() {
    }

    /** The dispatcher's semantics: one mark per place, contact-free enabling, proper endings per clause 6. */
    public static AnalysisReport analyzeBinary(PetriNet net, Options options) {
        FiringRule rule = FiringRule.of(net);
        PtNet pt = PtNet.of(net);
        StateSpace g = StateSpace.explore(new BinarySemantics(rule), options.limits(), options.cancelled(), options.threads());
        List<Race> races = races(g, net, rule);
        return report(g, pt, "binary", AnalysisReport.BINARY_ABSTRACTION, options, races, subnetProblems(net, options));
    }

    /** P/T semantics of a task net (its final places and ending rule are kept). */
    public static AnalysisReport analyzePt(PetriNet net, Options options) {
        return analyzePt(PtNet.of(net), options, subnetProblems(net, options));
    }

    public static AnalysisReport analyzePt(PtNet net, Options options) {
        return analyzePt(net, options, List.of());
    }

    private static AnalysisReport analyzePt(PtNet net, Options options, List<String> subnetProblems) {
        Invariants.Result p = Invariants.placeInvariants(net, options.maxInvariantRows());
        long[] bounds = Invariants.placeBounds(net, p.vectors());
        long maxBound = 0;
        boolean allCovered = net.places().size() > 0;
        for (long b : bounds) {
            allCovered &= b >= 0;
            maxBound = Math.max(maxBound, b);
        }
        int bits = allCovered ? Math.max(1, 64 - Long.numberOfLeadingZeros(maxBound)) : 8;
        StateSpace g;
        while (true) {
            g = StateSpace.explore(new PtSemantics(net, bits), options.limits(), options.cancelled(), options.threads());
            if (g.overflowState() < 0 || bits >= 62 || unboundedProof(g) != null) {
                break;
            }
            bits = Math.min(62, bits * 2);
        }
        return report(g, net, "pt", AnalysisReport.PT_ABSTRACTION, options, List.of(), subnetProblems, p);
    }

    private static AnalysisReport report(StateSpace g, PtNet net, String semantics, String abstraction,
                                         Options options, List<Race> races, List<String> subnet) {
        return report(g, net, semantics, abstraction, options, races, subnet,
                Invariants.placeInvariants(net, options.maxInvariantRows()));
    }

    private static AnalysisReport report(StateSpace g, PtNet net, String semantics, String abstraction,
                                         Options options, List<Race> races, List<String> subnet,
                                         Invariants.Result pInv) {
        Semantics sem = g.semantics();
        int pc = sem.placeCount();
        int tc = sem.transitionCount();
        int n = g.stateCount();
        int expanded = g.expanded();
        long[] m = new long[sem.words()];
        long[] max = new long[pc];
        long[] min = new long[pc];
        java.util.Arrays.fill(min, Long.MAX_VALUE);
        long maxPerMarking = 0;
        int unsafeState = -1;
        boolean[] ended = new boolean[n];
        boolean[] seen = new boolean[tc];
        long deadMarkings = 0;
        long deadlockCount = 0;
        List<Witness> deadlocks = new ArrayList<>();
        boolean binary = sem instanceof BinarySemantics;
        long[] orAll = new long[sem.words()];
        long[] andAll = new long[sem.words()];
        java.util.Arrays.fill(andAll, -1L);
        for (int s = 0; s < n; s++) {
            g.marking(s, m);
            long sum = 0;
            if (binary) {
                // one mark per place: bounds and constancy from word operations, not place by place
                for (int w = 0; w < m.length; w++) {
                    orAll[w] |= m[w];
                    andAll[w] &= m[w];
                    sum += Long.bitCount(m[w]);
                }
            }
            for (int p = 0; p < (binary ? 0 : pc); p++) {
                long k = sem.tokens(m, p);
                sum += k;
                if (k > max[p]) {
                    max[p] = k;
                }
                if (k < min[p]) {
                    min[p] = k;
                }
                if (k > 1 && unsafeState < 0) {
                    unsafeState = s;
                }
            }
            maxPerMarking = Math.max(maxPerMarking, sum);
            ended[s] = sem.isEnded(m);
            if (s < expanded) {
                int b = g.edgeBegin(s);
                int e = g.edgeEnd(s);
                for (int i = b; i < e; i++) {
                    seen[g.edgeTransition(i)] = true;
                }
                if (b == e) {
                    deadMarkings++;
                    if (!ended[s]) {
                        deadlockCount++;
                        if (deadlocks.size() < MAX_WITNESSES) {
                            deadlocks.add(witness(g, net, s));
                        }
                    }
                }
            }
        }
        if (binary && n > 0) {
            for (int p = 0; p < pc; p++) {
                max[p] = (orAll[p >>> 6] >>> p) & 1L;
                min[p] = (andAll[p >>> 6] >>> p) & 1L;
            }
        }
        boolean complete = g.complete();
        Map<String, Long> placeBounds = new LinkedHashMap<>();
        List<String> stable = new ArrayList<>();
        for (int p = 0; p < pc; p++) {
            placeBounds.put(net.places().get(p).id(), max[p]);
            if (min[p] == max[p]) {
                stable.add(net.places().get(p).id());
            }
        }
        List<String> unseen = new ArrayList<>();
        for (int t = 0; t < tc; t++) {
            if (!seen[t]) {
                unseen.add(net.transitions().get(t).id());
            }
        }
        Optional<Witness> unbounded = Optional.ofNullable(unboundedProof(g)).map(s -> witness(g, net, s));
        Optional<Boolean> bounded = unbounded.isPresent() ? Optional.of(false)
                : complete ? Optional.of(true) : Optional.empty();
        Optional<Witness> unsafe = unsafeState >= 0 ? Optional.of(witness(g, net, unsafeState)) : Optional.empty();
        Optional<Boolean> safe = unsafe.isPresent() || unbounded.isPresent() ? Optional.of(false)
                : complete ? Optional.of(true) : Optional.empty();
        Optional<Boolean> quasiLive = unseen.isEmpty() ? Optional.of(true)
                : complete ? Optional.of(false) : Optional.empty();

        Optional<Boolean> live = Optional.empty();
        Optional<List<String>> nonLive = Optional.empty();
        Optional<Boolean> endingAlways = Optional.empty();
        Optional<Witness> noEnding = Optional.empty();
        String stop = g.stopReason();
        if (complete && (long) n * GraphProperties.INTS_PER_STATE * 4 <= g.remainingBudget()) {
            GraphProperties gp = GraphProperties.of(g, ended);
            List<String> nl = new ArrayList<>();
            for (int t = 0; t < tc; t++) {
                if (!gp.live[t]) {
                    nl.add(net.transitions().get(t).id());
                }
            }
            nonLive = Optional.of(nl);
            live = Optional.of(nl.isEmpty());
            if (sem.hasEndings()) {
                endingAlways = Optional.of(gp.noEndingState < 0);
                if (gp.noEndingState >= 0) {
                    noEnding = Optional.of(witness(g, net, gp.noEndingState));
                }
            }
        } else if (complete) {
            stop = "liveness not computed: max-memory reached by the component pass";
        }
        if (live.isEmpty() && (deadMarkings > 0 || !unseen.isEmpty() && complete)) {
            live = Optional.of(false);
        }
        if (endingAlways.isEmpty() && sem.hasEndings() && deadlockCount > 0) {
            endingAlways = Optional.of(false);
            noEnding = Optional.of(deadlocks.get(0));
        }
        Optional<Boolean> stableMarking = complete ? Optional.of(!stable.isEmpty())
                : stable.isEmpty() ? Optional.of(false) : Optional.empty();

        Invariants.Result tInv = Invariants.transitionInvariants(net, options.maxInvariantRows());
        long[] sb = Invariants.placeBounds(net, pInv.vectors());
        Map<String, Long> structural = new LinkedHashMap<>();
        boolean covered = pc > 0 && pInv.complete();
        for (int p = 0; p < pc; p++) {
            if (sb[p] >= 0) {
                structural.put(net.places().get(p).id(), sb[p]);
            } else {
                covered = false;
            }
        }
        Optional<Boolean> structurallyBounded = covered ? Optional.of(true) : Optional.empty();
        return new AnalysisReport(net.name(), semantics, abstraction,
                n, g.edgeCount(), complete, stop, g.nanos() / 1e9, g.cpuNanos() / 1e9, g.memoryBytes(),
                bounded, safe, unsafe, unbounded, placeBounds, maxPerMarking,
                deadMarkings, deadlockCount, deadlocks,
                complete ? Optional.of(unseen) : Optional.empty(), quasiLive, live, nonLive,
                endingAlways, noEnding,
                stableMarking, complete ? Optional.of(stable) : Optional.empty(),
                races, subnet,
                named(pInv.vectors(), net, true), pInv.complete(),
                named(tInv.vectors(), net, false), tInv.complete(),
                structurallyBounded, structural);
    }

    private static List<Map<String, Long>> named(List<long[]> vectors, PtNet net, boolean places) {
        List<Map<String, Long>> out = new ArrayList<>();
        for (long[] v : vectors) {
            Map<String, Long> m = new LinkedHashMap<>();
            for (int i = 0; i < v.length; i++) {
                if (v[i] != 0) {
                    m.put(places ? net.places().get(i).id() : net.transitions().get(i).id(), v[i]);
                }
            }
            out.add(m);
        }
        return out;
    }

    static Witness witness(StateSpace g, PtNet net, int state) {
        Semantics sem = g.semantics();
        long[] m = new long[sem.words()];
        g.marking(state, m);
        Map<String, Long> marking = new LinkedHashMap<>();
        for (int p = 0; p < sem.placeCount(); p++) {
            long k = sem.tokens(m, p);
            if (k != 0) {
                marking.put(net.places().get(p).id(), k);
            }
        }
        List<String> seq = new ArrayList<>();
        for (int t : g.pathTo(state)) {
            seq.add(net.transitions().get(t).id());
        }
        return new Witness(marking, seq);
    }

    /**
     * When a P/T counter overflowed: the overflowing state, if its successor strictly covers a marking on
     * its own firing sequence (then that stretch of the sequence can be repeated forever), else null.
     * The witness is the state itself; its sequence ends with the repeatable stretch.
     */
    static Integer unboundedProof(StateSpace g) {
        int s = g.overflowState();
        if (s < 0) {
            return null;
        }
        Semantics sem = g.semantics();
        int pc = sem.placeCount();
        long[] cur = new long[sem.words()];
        g.marking(s, cur);
        long[] anc = new long[sem.words()];
        // the overflowing successor has more tokens somewhere than the state; compare the state itself
        int[] path = g.pathTo(s);
        long[] m = new long[sem.words()];
        sem.initial(m);
        List<long[]> markings = new ArrayList<>();
        markings.add(m.clone());
        for (int t : path) {
            sem.fire(m, t);
            markings.add(m.clone());
        }
        for (int i = 0; i < markings.size() - 1; i++) {
            anc = markings.get(i);
            boolean covers = true;
            boolean strict = false;
            for (int p = 0; p < pc && covers; p++) {
                long a = sem.tokens(anc, p);
                long b = sem.tokens(cur, p);
                covers = b >= a;
                strict |= b > a;
            }
            if (covers && strict) {
                return s;
            }
        }
        return null;
    }

    /** Pairs of transitions with equal triggers enabled together somewhere; the first (nearest) witness each. */
    private static List<Race> races(StateSpace g, PetriNet net, FiringRule rule) {
        List<Transition> ts = net.transitions();
        Map<Trigger, Integer> groups = new HashMap<>();
        Map<Trigger, Integer> sizes = new HashMap<>();
        for (Transition t : ts) {
            t.trigger().ifPresent(tr -> sizes.merge(tr, 1, Integer::sum));
        }
        int[] group = new int[ts.size()];
        for (int i = 0; i < ts.size(); i++) {
            Optional<Trigger> tr = ts.get(i).trigger();
            group[i] = tr.isPresent() && sizes.get(tr.get()) > 1
                    ? groups.computeIfAbsent(tr.get(), k -> groups.size()) : -1;
        }
        if (groups.isEmpty()) {
            return List.of();
        }
        PtNet pt = PtNet.of(net);
        Map<Long, Race> found = new LinkedHashMap<>();
        int[] enabled = new int[ts.size()];
        for (int s = 0; s < g.expanded(); s++) {
            int k = 0;
            for (int e = g.edgeBegin(s); e < g.edgeEnd(s); e++) {
                int t = g.edgeTransition(e);
                if (group[t] >= 0) {
                    enabled[k++] = t;
                }
            }
            for (int i = 0; i < k; i++) {
                for (int j = i + 1; j < k; j++) {
                    int a = enabled[i];
                    int b = enabled[j];
                    if (group[a] != group[b]) {
                        continue;
                    }
                    long key = (long) Math.min(a, b) << 32 | Math.max(a, b);
                    if (!found.containsKey(key)) {
                        Transition ta = ts.get(Math.min(a, b));
                        Transition tb = ts.get(Math.max(a, b));
                        found.put(key, new Race(ta.id(), tb.id(), describe(ta.trigger().orElseThrow()),
                                sharesInput(net, ta.id(), tb.id()), ta.guard().isPresent() && tb.guard().isPresent(),
                                witness(g, pt, s)));
                    }
                }
            }
        }
        return new ArrayList<>(found.values());
    }

    private static boolean sharesInput(PetriNet net, String a, String b) {
        for (var x : net.arcs()) {
            if (x.to().equals(a) && x.kind() == org.robograph.nets.model.ArcKind.NORMAL) {
                for (var y : net.arcs()) {
                    if (y.to().equals(b) && y.from().equals(x.from())
                            && y.kind() == org.robograph.nets.model.ArcKind.NORMAL) {
                        return true;
                    }
                }
            }
        }
        return false;
    }

    static String describe(Trigger trigger) {
        if (trigger instanceof Trigger.OnMessage msg) {
            return "message " + msg.type() + msg.from().map(f -> " from " + f).orElse("");
        }
        return "timer " + ((Trigger.OnTimer) trigger).name();
    }

    /** {@code <run net=...>} actions checked against the called nets; see {@link SubnetCalls}. */
    static List<String> subnetProblems(PetriNet net, Options options) {
        return options.library().map(library -> SubnetCalls.problems(net, library)).orElse(List.of());
    }
}
