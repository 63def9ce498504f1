package org.robograph.nets.analysis;

import java.util.List;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.Marking;

/**
 * The dispatcher's rule, {@link FiringRule}, compiled into flat per-transition masks for the explorer. The
 * masks are read from {@code FiringRule} itself, not rebuilt from the arcs, so there is still one rule:
 * <ul>
 * <li>{@code need} = the unmarked inputs that {@link FiringRule#blocking} names in the empty marking
 *     ({@code pre ∪ read}); {@code forbid} = the marked inhibitors and occupied outputs it names in the full
 *     marking ({@code inh ∪ (post \ pre)}). Enabled iff {@code (m & need) == need && (m & forbid) == 0},
 *     which is {@code FiringRule.isEnabled} word for word.</li>
 * <li>{@code set} = {@link FiringRule#fireInPlace} applied to the empty marking ({@code post}) and
 *     {@code keep} = applied to the full marking ({@code ~pre ∪ post}); the successor is
 *     {@code (m & keep) | set}, equal to {@code (m & ~pre) | post} for every {@code m}.</li>
 * </ul>
 * Construction then checks the masks against {@code FiringRule.isEnabled} on probes that pin them down
 * (see {@link #verify}) and fails loudly on a mismatch; a property test compares both on random nets. Which transitions to test is a local shortcut: one chosen place of {@code pre ∪ read} per
 * transition must be marked for it to be enabled, so only the transitions watching a marked place are tested.
 */
final class BinarySemantics implements Semantics {
    private final FiringRule rule;
    private final long[] initial;
    private final int words;
    private final int transitionWords;
    private final int transitionCount;

    // per transition t, words [t * words, (t + 1) * words)
    private final long[] need;
    private final long[] forbid;
    private final long[] keep;
    private final long[] set;

    // watch[p * transitionWords ..]: transitions whose watched place (one of pre ∪ read) is p; always: none
    private final long[] watch;
    private final long[] always;
    private final long[] candidates;

    BinarySemantics(FiringRule rule) {
        this.rule = rule;
        this.initial = rule.initialMarking().toWords();
        this.words = rule.words();
        this.transitionCount = rule.transitionCount();
        this.transitionWords = (transitionCount + 63) >>> 6;
        int pc = rule.placeCount();
        need = new long[transitionCount * words];
        forbid = new long[transitionCount * words];
        keep = new long[transitionCount * words];
        set = new long[transitionCount * words];
        Marking empty = Marking.empty(pc);
        Marking full = Marking.of(pc, java.util.stream.IntStream.range(0, pc).toArray());
        for (int t = 0; t < transitionCount; t++) {
            FiringRule.Blocking none = rule.blocking(empty, t);
            FiringRule.Blocking all = rule.blocking(full, t);
            int base = t * words;
            place(need, base, none.unmarkedInputs());
            place(forbid, base, all.markedInhibitors());
            place(forbid, base, all.occupiedOutputs());
            long[] probe = new long[words];
            rule.fireInPlace(probe, t);
            System.arraycopy(probe, 0, set, base, words);
            probe = full.toWords();
            rule.fireInPlace(probe, t);
            System.arraycopy(probe, 0, keep, base, words);
            verify(t);
        }
        watch = new long[pc * transitionWords];
        always = new long[transitionWords];
        candidates = new long[transitionWords];
        chooseWatchedPlaces(pc);
    }

    /** A copy for another thread: the same compiled tables, its own scratch space. */
    private BinarySemantics(BinarySemantics other) {
        this.rule = other.rule;
        this.initial = other.initial;
        this.words = other.words;
        this.transitionWords = other.transitionWords;
        this.transitionCount = other.transitionCount;
        this.need = other.need;
        this.forbid = other.forbid;
        this.keep = other.keep;
        this.set = other.set;
        this.watch = other.watch;
        this.always = other.always;
        this.candidates = new long[transitionWords];
    }

    @Override
    public Semantics forThread() {
        return new BinarySemantics(this);
    }

    private void place(long[] mask, int base, List<String> ids) {
        for (String id : ids) {
            int p = rule.placeIndex(id).orElseThrow();
            mask[base + (p >>> 6)] |= 1L << p;
        }
    }

    /**
     * FiringRule's test has the form {@code m ⊇ N && m ∩ X = ∅}. When it accepts {@code need} and the
     * marking of every place outside {@code forbid}, rejects {@code need} minus any needed place and
     * {@code need} plus any forbidden place, then {@code N = need} and {@code X = forbid}. A transition the
     * compiled masks never enable (a place both needed and forbidden) must be rejected at {@code need}.
     * Probes: 2 + |need| + |forbid| per transition.
     */
    private void verify(int t) {
        int base = t * words;
        long[] m = java.util.Arrays.copyOfRange(need, base, base + words);
        boolean satisfiable = true;
        for (int w = 0; w < words; w++) {
            satisfiable &= (need[base + w] & forbid[base + w]) == 0;
        }
        if (rule.isEnabled(m, t) != satisfiable) {
            throw mismatch(t);
        }
        if (!satisfiable) {
            return;
        }
        long[] allowed = new long[words];
        for (int p = 0; p < rule.placeCount(); p++) {
            allowed[p >>> 6] |= 1L << p;
        }
        for (int w = 0; w < words; w++) {
            allowed[w] &= ~forbid[base + w];
        }
        if (!rule.isEnabled(allowed, t)) {
            throw mismatch(t);
        }
        for (int w = 0; w < words; w++) {
            long bits = need[base + w] | forbid[base + w];
            while (bits != 0) {
                long bit = Long.lowestOneBit(bits);
                bits &= bits - 1;
                m[w] ^= bit;
                boolean enabled = rule.isEnabled(m, t);
                m[w] ^= bit;
                if (enabled) {
                    throw mismatch(t);
                }
            }
        }
    }

    private IllegalStateException mismatch(int t) {
        return new IllegalStateException("compiled firing rule disagrees with FiringRule on transition '"
                + rule.transitionId(t) + "'");
    }

    private void chooseWatchedPlaces(int pc) {
        int[] load = new int[pc];
        java.util.List<java.util.List<Integer>> wanted = new java.util.ArrayList<>();
        for (int t = 0; t < transitionCount; t++) {
            wanted.add(new java.util.ArrayList<>());
        }
        for (Arc a : rule.net().arcs()) {
            if (a.kind() == ArcKind.INHIBITOR) {
                continue;
            }
            var p = rule.placeIndex(a.from());
            var t = rule.transitionIndex(a.to());
            if (p.isPresent() && t.isPresent()) {
                wanted.get(t.get()).add(p.get());
            }
        }
        for (int t = 0; t < transitionCount; t++) {
            int best = -1;
            for (int p : wanted.get(t)) {
                // only a place the compiled rule really needs may stand for the transition
                boolean needed = (need[t * words + (p >>> 6)] & (1L << p)) != 0;
                if (needed && (best < 0 || load[p] < load[best])) {
                    best = p;
                }
            }
            if (best < 0) {
                always[t >>> 6] |= 1L << t;
            } else {
                load[best]++;
                watch[best * transitionWords + (t >>> 6)] |= 1L << t;
            }
        }
    }

    FiringRule rule() {
        return rule;
    }

    @Override
    public int words() {
        return words;
    }

    @Override
    public int placeCount() {
        return rule.placeCount();
    }

    @Override
    public int transitionCount() {
        return transitionCount;
    }

    @Override
    public void initial(long[] out) {
        System.arraycopy(initial, 0, out, 0, initial.length);
    }

    @Override
    public boolean isEnabled(long[] marking, int transition) {
        return rule.isEnabled(marking, transition);
    }

    @Override
    public boolean fire(long[] marking, int transition) {
        rule.fireInPlace(marking, transition);
        return true;
    }

    /** Clause 1 on the compiled masks; equal to {@link FiringRule#isEnabled(long[], int)}. */
    boolean isEnabledCompiled(long[] m, int t) {
        int base = t * words;
        for (int w = 0; w < words; w++) {
            long x = m[w];
            long n = need[base + w];
            if ((x & n) != n || (x & forbid[base + w]) != 0) {
                return false;
            }
        }
        return true;
    }

    @Override
    public int successors(long[] m, long[] out, int[] transitions, int at) {
        final int words = this.words;
        final int tw = transitionWords;
        final long[] mask = candidates;
        System.arraycopy(always, 0, mask, 0, tw);
        for (int w = 0; w < words; w++) {
            long bits = m[w];
            while (bits != 0) {
                int base = ((w << 6) + Long.numberOfTrailingZeros(bits)) * tw;
                for (int i = 0; i < tw; i++) {
                    mask[i] |= watch[base + i];
                }
                bits &= bits - 1;
            }
        }
        int k = at;
        for (int mw = 0; mw < tw; mw++) {
            long bits = mask[mw];
            while (bits != 0) {
                int t = (mw << 6) + Long.numberOfTrailingZeros(bits);
                bits &= bits - 1;
                int base = t * words;
                boolean enabled = true;
                for (int w = 0; w < words; w++) {
                    long x = m[w];
                    long n = need[base + w];
                    if ((x & n) != n || (x & forbid[base + w]) != 0) {
                        enabled = false;
                        break;
                    }
                }
                if (enabled) {
                    int o = k * words;
                    for (int w = 0; w < words; w++) {
                        out[o + w] = (m[w] & keep[base + w]) | set[base + w];
                    }
                    transitions[k++] = t;
                }
            }
        }
        return k - at;
    }

    @Override
    public long tokens(long[] marking, int place) {
        return (marking[place >>> 6] >>> place) & 1L;
    }

    @Override
    public boolean isEnded(long[] marking) {
        return rule.isEnded(marking);
    }

    @Override
    public boolean hasEndings() {
        return true;
    }
}
