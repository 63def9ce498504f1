package org.robograph.nets.analysis;

import org.robograph.nets.model.FiringRule;

/** The dispatcher's rule, delegated word for word to {@link FiringRule}: no second implementation. */
final class BinarySemantics implements Semantics {
    private final FiringRule rule;
    private final long[] initial;

    BinarySemantics(FiringRule rule) {
        this.rule = rule;
        this.initial = rule.initialMarking().toWords();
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
