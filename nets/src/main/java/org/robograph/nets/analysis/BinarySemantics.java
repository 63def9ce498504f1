package org.robograph.nets.analysis;

import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.FiringRule;

/**
 * The dispatcher's rule, delegated word for word to {@link FiringRule}: no second implementation. Only
 * the choice of which transitions to ask about is local: a transition can only be enabled when one chosen
 * place of its {@code pre ∪ read} set is marked.
 */
final class BinarySemantics implements Semantics {
    private final FiringRule rule;
    private final long[] initial;

    // watch[p]: transitions whose chosen "watch" place (one of pre ∪ read) is p; always: those with none
    private final long[][] watch;
    private final long[] always;

    BinarySemantics(FiringRule rule) {
        this.rule = rule;
        this.initial = rule.initialMarking().toWords();
        int tw = (rule.transitionCount() + 63) >>> 6;
        watch = new long[rule.placeCount()][tw];
        always = new long[tw];
        int[] load = new int[rule.placeCount()];
        java.util.List<java.util.List<Integer>> need = new java.util.ArrayList<>();
        for (int t = 0; t < rule.transitionCount(); t++) {
            need.add(new java.util.ArrayList<>());
        }
        for (Arc a : rule.net().arcs()) {
            if (a.kind() == ArcKind.INHIBITOR) {
                continue;
            }
            var p = rule.placeIndex(a.from());
            var t = rule.transitionIndex(a.to());
            if (p.isPresent() && t.isPresent()) {
                need.get(t.get()).add(p.get());
            }
        }
        for (int t = 0; t < rule.transitionCount(); t++) {
            int best = -1;
            for (int p : need.get(t)) {
                if (best < 0 || load[p] < load[best]) {
                    best = p;
                }
            }
            if (best < 0) {
                always[t >>> 6] |= 1L << t;
            } else {
                load[best]++;
                watch[best][t >>> 6] |= 1L << t;
            }
        }
    }

    @Override
    public void candidates(long[] marking, long[] mask) {
        System.arraycopy(always, 0, mask, 0, always.length);
        for (int w = 0; w < marking.length; w++) {
            long bits = marking[w];
            while (bits != 0) {
                long[] x = watch[(w << 6) + Long.numberOfTrailingZeros(bits)];
                for (int i = 0; i < mask.length; i++) {
                    mask[i] |= x[i];
                }
                bits &= bits - 1;
            }
        }
    }

    FiringRule rule() {
        return rule;
    }

    @Override
    public int words() {
        return rule.words();
    }

    @Override
    public int placeCount() {
        return rule.placeCount();
    }

    @Override
    public int transitionCount() {
        return rule.transitionCount();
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
