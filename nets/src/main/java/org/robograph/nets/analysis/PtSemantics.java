package org.robograph.nets.analysis;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.robograph.nets.model.ArcKind;

/**
 * Ordinary P/T semantics over token counters packed {@code bits} to a field, {@code 64 / bits} fields to a
 * word (no field straddles two words). Enabled: every input place holds at least its arc weight (read arcs:
 * at least their weight, without consuming), every inhibitor place fewer tokens than its arc weight.
 * Firing subtracts input weights and adds output weights; a count that would not fit in a field is reported
 * as an overflow rather than wrapped.
 */
final class PtSemantics implements Semantics {
    private final PtNet net;
    private final int placeCount;
    private final int bits;
    private final int perWord;
    private final int words;
    private final long fieldMask;
    // per transition: places to test (word, shift, minimum) and to inhibit (word, shift, limit), flattened
    private final int[][] testWord;
    private final int[][] testShift;
    private final long[][] testMin;
    private final int[][] inhWord;
    private final int[][] inhShift;
    private final long[][] inhLimit;
    // growth checks: places whose count rises, with the largest count allowed before firing
    private final int[][] growWord;
    private final int[][] growShift;
    private final long[][] growMax;
    // per transition: signed word deltas (post - pre), only the words it changes
    private final int[][] deltaWord;
    private final long[][] delta;
    private final long[] initial;
    private final boolean hasFinals;

    PtSemantics(PtNet net, int bits) {
        if (bits < 1 || bits > 62) {
            throw new IllegalArgumentException("bits per place must be 1..62, got " + bits);
        }
        this.net = net;
        this.placeCount = net.places().size();
        this.bits = bits;
        this.perWord = 64 / bits;
        this.words = Math.max(1, (placeCount + perWord - 1) / perWord);
        this.fieldMask = (1L << bits) - 1;
        Map<String, Integer> places = new HashMap<>();
        for (int p = 0; p < placeCount; p++) {
            places.put(net.places().get(p).id(), p);
        }
        Map<String, Integer> transitions = new HashMap<>();
        for (int t = 0; t < net.transitions().size(); t++) {
            transitions.put(net.transitions().get(t).id(), t);
        }
        int tc = net.transitions().size();
        long[][] pre = new long[tc][placeCount];
        long[][] read = new long[tc][placeCount];
        long[][] inh = new long[tc][placeCount];
        long[][] post = new long[tc][placeCount];
        for (PtNet.Arc a : net.arcs()) {
            Integer sp = places.get(a.source());
            Integer tt = transitions.get(a.target());
            Integer st = transitions.get(a.source());
            Integer tp = places.get(a.target());
            if (sp != null && tt != null) {
                switch (a.kind()) {
                    case NORMAL -> pre[tt][sp] += a.weight();
                    case READ -> read[tt][sp] = Math.max(read[tt][sp], a.weight());
                    case INHIBITOR -> inh[tt][sp] = inh[tt][sp] == 0 ? a.weight() : Math.min(inh[tt][sp], a.weight());
                }
            } else if (st != null && tp != null && a.kind() == ArcKind.NORMAL) {
                post[st][tp] += a.weight();
            } else {
                throw new IllegalArgumentException("arc '" + a.id() + "' does not join a place and a transition");
            }
        }
        testWord = new int[tc][];
        testShift = new int[tc][];
        testMin = new long[tc][];
        inhWord = new int[tc][];
        inhShift = new int[tc][];
        inhLimit = new long[tc][];
        growWord = new int[tc][];
        growShift = new int[tc][];
        growMax = new long[tc][];
        deltaWord = new int[tc][];
        delta = new long[tc][];
        for (int t = 0; t < tc; t++) {
            List<long[]> tests = new ArrayList<>();
            List<long[]> inhibits = new ArrayList<>();
            List<long[]> grows = new ArrayList<>();
            long[] wordDelta = new long[words];
            boolean[] touched = new boolean[words];
            for (int p = 0; p < placeCount; p++) {
                long need = Math.max(pre[t][p], read[t][p]);
                if (need > 0) {
                    tests.add(new long[] {p, need});
                }
                if (inh[t][p] > 0) {
                    inhibits.add(new long[] {p, inh[t][p]});
                }
                long d = post[t][p] - pre[t][p];
                if (d > 0) {
                    if (d > fieldMask) {
                        grows.add(new long[] {p, -1});
                    } else {
                        grows.add(new long[] {p, fieldMask - d});
                    }
                }
                if (d != 0) {
                    wordDelta[word(p)] += d << shift(p);
                    touched[word(p)] = true;
                }
            }
            testWord[t] = tests.stream().mapToInt(x -> word((int) x[0])).toArray();
            testShift[t] = tests.stream().mapToInt(x -> shift((int) x[0])).toArray();
            testMin[t] = tests.stream().mapToLong(x -> x[1]).toArray();
            inhWord[t] = inhibits.stream().mapToInt(x -> word((int) x[0])).toArray();
            inhShift[t] = inhibits.stream().mapToInt(x -> shift((int) x[0])).toArray();
            inhLimit[t] = inhibits.stream().mapToLong(x -> x[1]).toArray();
            growWord[t] = grows.stream().mapToInt(x -> word((int) x[0])).toArray();
            growShift[t] = grows.stream().mapToInt(x -> shift((int) x[0])).toArray();
            growMax[t] = grows.stream().mapToLong(x -> x[1]).toArray();
            int n = 0;
            for (boolean b : touched) {
                n += b ? 1 : 0;
            }
            deltaWord[t] = new int[n];
            delta[t] = new long[n];
            n = 0;
            for (int w = 0; w < words; w++) {
                if (touched[w]) {
                    deltaWord[t][n] = w;
                    delta[t][n] = wordDelta[w];
                    n++;
                }
            }
        }
        initial = new long[words];
        boolean anyFinal = false;
        for (int p = 0; p < placeCount; p++) {
            PtNet.Place place = net.places().get(p);
            if (place.initial() > fieldMask) {
                throw new IllegalArgumentException("initial marking " + place.initial() + " of place '" + place.id()
                        + "' does not fit in " + bits + " bits");
            }
            initial[word(p)] |= place.initial() << shift(p);
            anyFinal |= place.isFinal();
        }
        hasFinals = anyFinal;
    }

    int bits() {
        return bits;
    }

    PtNet net() {
        return net;
    }

    private int word(int p) {
        return p / perWord;
    }

    private int shift(int p) {
        return (p % perWord) * bits;
    }

    @Override
    public int words() {
        return words;
    }

    @Override
    public int placeCount() {
        return placeCount;
    }

    @Override
    public int transitionCount() {
        return testWord.length;
    }

    @Override
    public void initial(long[] out) {
        System.arraycopy(initial, 0, out, 0, words);
    }

    @Override
    public boolean isEnabled(long[] m, int t) {
        int[] tw = testWord[t];
        int[] ts = testShift[t];
        long[] tm = testMin[t];
        for (int i = 0; i < tw.length; i++) {
            if (((m[tw[i]] >>> ts[i]) & fieldMask) < tm[i]) {
                return false;
            }
        }
        int[] iw = inhWord[t];
        int[] is = inhShift[t];
        long[] il = inhLimit[t];
        for (int i = 0; i < iw.length; i++) {
            if (((m[iw[i]] >>> is[i]) & fieldMask) >= il[i]) {
                return false;
            }
        }
        return true;
    }

    @Override
    public boolean fire(long[] m, int t) {
        return fireAt(m, 0, t);
    }

    /** {@link #fire} on the marking at {@code m[off .. off + words)}. */
    private boolean fireAt(long[] m, int off, int t) {
        int[] gw = growWord[t];
        int[] gs = growShift[t];
        long[] gm = growMax[t];
        for (int i = 0; i < gw.length; i++) {
            if (((m[off + gw[i]] >>> gs[i]) & fieldMask) > gm[i]) {
                return false;
            }
        }
        int[] dw = deltaWord[t];
        long[] d = delta[t];
        for (int i = 0; i < dw.length; i++) {
            m[off + dw[i]] += d[i];
        }
        return true;
    }

    /** Keeps no scratch space: one instance serves every thread. */
    @Override
    public Semantics forThread() {
        return this;
    }

    @Override
    public int successors(long[] m, long[] out, int[] transitions, int at) {
        int k = at;
        for (int t = 0; t < testWord.length; t++) {
            if (!isEnabled(m, t)) {
                continue;
            }
            System.arraycopy(m, 0, out, k * words, words);
            if (!fireAt(out, k * words, t)) {
                return -1;
            }
            transitions[k++] = t;
        }
        return k - at;
    }

    @Override
    public long tokens(long[] m, int place) {
        return (m[word(place)] >>> shift(place)) & fieldMask;
    }

    @Override
    public boolean isEnded(long[] m) {
        if (!net.taskNet()) {
            return false;
        }
        boolean any = false;
        for (int p = 0; p < placeCount; p++) {
            if (tokens(m, p) != 0) {
                any = true;
                if (hasFinals && !net.places().get(p).isFinal()) {
                    return false;
                }
            }
        }
        return hasFinals ? any : !any;
    }

    @Override
    public boolean hasEndings() {
        return net.taskNet();
    }
}
