package org.robograph.nets.model;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The one implementation of NET-FORMAT.md "Execution" 1–2 and 6 (enabling, firing, ending) for binary
 * nets, shared by the dispatcher and the analyzer. Built once per net: each transition's arc sets are
 * packed into bit masks so that enabling is a few word operations.
 *
 * <p>Enabled: {@code pre ∪ read} all marked, {@code inh} all empty, {@code post \ pre} all empty
 * (contact-free). Firing: unmark {@code pre}, mark {@code post}; a place in both is left and re-entered.
 */
public final class FiringRule {
    private final PetriNet net;
    private final int placeCount;
    private final int words;
    private final Map<String, Integer> placeIndex = new HashMap<>();
    private final Map<String, Integer> transitionIndex = new HashMap<>();
    private final long[][] pre;
    private final long[][] need;
    private final long[][] inhibit;
    private final long[][] post;
    private final long[][] contact;
    private final int[][] entered;
    private final long[] finals;
    private final boolean hasFinals;
    private final long[] initial;

    private FiringRule(PetriNet net) {
        this.net = net;
        this.placeCount = net.places().size();
        this.words = Marking.wordsFor(placeCount);
        for (int i = 0; i < placeCount; i++) {
            placeIndex.putIfAbsent(net.places().get(i).id(), i);
        }
        int tc = net.transitions().size();
        for (int i = 0; i < tc; i++) {
            transitionIndex.putIfAbsent(net.transitions().get(i).id(), i);
        }
        pre = new long[tc][words];
        long[][] read = new long[tc][words];
        inhibit = new long[tc][words];
        post = new long[tc][words];
        for (Arc arc : net.arcs()) {
            addArc(arc, read);
        }
        need = new long[tc][words];
        contact = new long[tc][words];
        entered = new int[tc][];
        for (int t = 0; t < tc; t++) {
            for (int w = 0; w < words; w++) {
                need[t][w] = pre[t][w] | read[t][w];
                contact[t][w] = post[t][w] & ~pre[t][w];
            }
            entered[t] = indexes(post[t]);
        }
        finals = new long[words];
        initial = new long[words];
        for (int p = 0; p < placeCount; p++) {
            if (net.places().get(p).isFinal()) {
                finals[p >>> 6] |= 1L << p;
            }
            if (net.places().get(p).marked()) {
                initial[p >>> 6] |= 1L << p;
            }
        }
        hasFinals = net.hasFinalPlaces();
    }

    /** Compiles the rule for a net whose arcs join existing places and transitions. */
    public static FiringRule of(PetriNet net) {
        return new FiringRule(net);
    }

    private void addArc(Arc arc, long[][] read) {
        Integer fromPlace = placeIndex.get(arc.from());
        Integer toPlace = placeIndex.get(arc.to());
        Integer fromTransition = transitionIndex.get(arc.from());
        Integer toTransition = transitionIndex.get(arc.to());
        if (fromPlace != null && toTransition != null) {
            long[][] target = switch (arc.kind()) {
                case NORMAL -> pre;
                case READ -> read;
                case INHIBITOR -> inhibit;
            };
            set(target[toTransition], fromPlace);
        } else if (fromTransition != null && toPlace != null && arc.kind() == ArcKind.NORMAL) {
            set(post[fromTransition], toPlace);
        } else {
            throw new IllegalArgumentException("arc '" + arc.label() + "' does not join a place and a transition"
                    + " the firing rule can use (validate the net first)");
        }
    }

    private static void set(long[] mask, int p) {
        mask[p >>> 6] |= 1L << p;
    }

    private static int[] indexes(long[] mask) {
        List<Integer> out = new ArrayList<>();
        for (int w = 0; w < mask.length; w++) {
            long bits = mask[w];
            while (bits != 0) {
                out.add((w << 6) + Long.numberOfTrailingZeros(bits));
                bits &= bits - 1;
            }
        }
        return out.stream().mapToInt(Integer::intValue).toArray();
    }

    public PetriNet net() {
        return net;
    }

    public int placeCount() {
        return placeCount;
    }

    public int transitionCount() {
        return pre.length;
    }

    /** Number of 64-bit words in a packed marking of this net. */
    public int words() {
        return words;
    }

    public Optional<Integer> placeIndex(String id) {
        return Optional.ofNullable(placeIndex.get(id));
    }

    public Optional<Integer> transitionIndex(String id) {
        return Optional.ofNullable(transitionIndex.get(id));
    }

    public String placeId(int place) {
        return net.places().get(place).id();
    }

    public String transitionId(int transition) {
        return net.transitions().get(transition).id();
    }

    public Marking initialMarking() {
        return new Marking(placeCount, initial.clone());
    }

    public boolean isEnabled(Marking marking, int transition) {
        return isEnabled(check(marking).words(), transition);
    }

    /** Clause 1 on packed words: the analyzer's hot path, no allocation. */
    public boolean isEnabled(long[] marking, int transition) {
        long[] n = need[transition];
        long[] i = inhibit[transition];
        long[] c = contact[transition];
        for (int w = 0; w < words; w++) {
            long m = marking[w];
            if ((m & n[w]) != n[w] || (m & (i[w] | c[w])) != 0) {
                return false;
            }
        }
        return true;
    }

    /** Clause 2 on the marking: the successor marking. Throws when {@code transition} is not enabled. */
    public Marking fire(Marking marking, int transition) {
        if (!isEnabled(marking, transition)) {
            throw new IllegalStateException("transition '" + transitionId(transition) + "' is not enabled in "
                    + describe(marking));
        }
        long[] next = marking.words().clone();
        fireInPlace(next, transition);
        return new Marking(placeCount, next);
    }

    /** Clause 2 on packed words, in place, without checking enabling (the caller has). */
    public void fireInPlace(long[] marking, int transition) {
        long[] p = pre[transition];
        long[] q = post[transition];
        for (int w = 0; w < words; w++) {
            marking[w] = (marking[w] & ~p[w]) | q[w];
        }
    }

    /** The places entered by firing {@code transition}, in declaration order; their entry actions run. */
    public int[] enteredPlaces(int transition) {
        return entered[transition].clone();
    }

    /**
     * Clause 6: a net with final places has ended when something is marked and every marked place is
     * final; a net without final places when nothing is marked.
     */
    public boolean isEnded(Marking marking) {
        return isEnded(check(marking).words());
    }

    public boolean isEnded(long[] marking) {
        boolean any = false;
        for (int w = 0; w < words; w++) {
            long m = marking[w];
            if (hasFinals && (m & ~finals[w]) != 0) {
                return false;
            }
            any |= m != 0;
        }
        return hasFinals ? any : !any;
    }

    /** Why {@code transition} is not enabled in {@code marking}; all lists empty when it is. */
    public Blocking blocking(Marking marking, int transition) {
        long[] m = check(marking).words();
        List<String> unmarked = new ArrayList<>();
        List<String> inhibiting = new ArrayList<>();
        List<String> occupied = new ArrayList<>();
        for (int p = 0; p < placeCount; p++) {
            int w = p >>> 6;
            long bit = 1L << p;
            boolean marked = (m[w] & bit) != 0;
            if ((need[transition][w] & bit) != 0 && !marked) {
                unmarked.add(placeId(p));
            }
            if ((inhibit[transition][w] & bit) != 0 && marked) {
                inhibiting.add(placeId(p));
            }
            if ((contact[transition][w] & bit) != 0 && marked) {
                occupied.add(placeId(p));
            }
        }
        return new Blocking(unmarked, inhibiting, occupied);
    }

    /** Marked place ids, in declaration order. */
    public List<String> describe(Marking marking) {
        return check(marking).marked().mapToObj(this::placeId).toList();
    }

    private Marking check(Marking marking) {
        if (marking.placeCount() != placeCount) {
            throw new IllegalArgumentException("marking over " + marking.placeCount() + " places used with net '"
                    + net.name() + "' of " + placeCount + " places");
        }
        return marking;
    }

    /**
     * What keeps a transition from being enabled: input or read places without a mark, marked places
     * behind inhibitor arcs, and marked output places (contact).
     */
    public record Blocking(List<String> unmarkedInputs, List<String> markedInhibitors, List<String> occupiedOutputs) {
        public Blocking {
            unmarkedInputs = List.copyOf(unmarkedInputs);
            markedInhibitors = List.copyOf(markedInhibitors);
            occupiedOutputs = List.copyOf(occupiedOutputs);
        }

        public boolean isEnabled() {
            return unmarkedInputs.isEmpty() && markedInhibitors.isEmpty() && occupiedOutputs.isEmpty();
        }
    }
}
