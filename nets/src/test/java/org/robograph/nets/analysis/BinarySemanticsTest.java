package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Random;
import java.util.Set;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.Marking;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.PetriNetBuilder;

/**
 * The explorer's compiled masks against the dispatcher's {@link FiringRule} on random nets (normal, read and
 * inhibitor arcs, self-loops, one to three marking words) and random markings: the same transitions enabled,
 * the same successors, and the same reachability graph as a plain breadth-first search through FiringRule.
 */
class BinarySemanticsTest {
    /** A random net: each transition gets a few arcs of every kind to random places. */
    static PetriNet randomNet(long seed, int places, int transitions) {
        Random r = new Random(seed);
        PetriNetBuilder b = PetriNet.builder("RANDOM_" + seed);
        for (int p = 0; p < places; p++) {
            if (r.nextInt(3) == 0) {
                b.markedPlace("p" + p);
            } else if (r.nextInt(8) == 0) {
                b.finalPlace("p" + p);
            } else {
                b.place("p" + p);
            }
        }
        for (int t = 0; t < transitions; t++) {
            String id = "t" + t;
            b.transition(id);
            int arcs = 1 + r.nextInt(5);
            for (int i = 0; i < arcs; i++) {
                String place = "p" + r.nextInt(places);
                switch (r.nextInt(6)) {
                    case 0, 1 -> b.arc(place, id);
                    case 2 -> b.arc(place, id, ArcKind.READ);
                    case 3 -> b.arc(place, id, ArcKind.INHIBITOR);
                    default -> b.arc(id, place);
                }
            }
            if (r.nextInt(6) == 0) {
                String loop = "p" + r.nextInt(places);
                b.arc(loop, id).arc(id, loop);
            }
        }
        return b.build();
    }

    /** Random markings, half of them built around some transition's input places so that it is likely enabled. */
    static long[] randomMarking(Random r, FiringRule rule) {
        long[] m = new long[rule.words()];
        for (int p = 0; p < rule.placeCount(); p++) {
            if (r.nextInt(4) == 0) {
                m[p >>> 6] |= 1L << p;
            }
        }
        if (r.nextBoolean() && rule.transitionCount() > 0) {
            int t = r.nextInt(rule.transitionCount());
            FiringRule.Blocking why = rule.blocking(Marking.fromWords(rule.placeCount(), m), t);
            for (String id : why.unmarkedInputs()) {
                int p = rule.placeIndex(id).orElseThrow();
                m[p >>> 6] |= 1L << p;
            }
            if (r.nextBoolean()) {
                for (String id : why.occupiedOutputs()) {
                    int p = rule.placeIndex(id).orElseThrow();
                    m[p >>> 6] &= ~(1L << p);
                }
            }
        }
        return m;
    }

    @Property(tries = 300)
    void compiledMasksEnableAndFireExactlyAsFiringRule(@ForAll long seed,
                                                       @ForAll @IntRange(min = 1, max = 150) int places,
                                                       @ForAll @IntRange(min = 1, max = 70) int transitions) {
        PetriNet net = randomNet(seed, places, transitions);
        FiringRule rule = FiringRule.of(net);
        BinarySemantics compiled = new BinarySemantics(rule);
        Random r = new Random(seed ^ 0x5DEECE66DL);
        int words = rule.words();
        long[] out = new long[transitions * words];
        int[] fired = new int[transitions];
        for (int i = 0; i < 40; i++) {
            long[] m = randomMarking(r, rule);
            long[] before = m.clone();
            List<Integer> expectedTransitions = new ArrayList<>();
            List<long[]> expectedSuccessors = new ArrayList<>();
            for (int t = 0; t < transitions; t++) {
                assertThat(compiled.isEnabledCompiled(m, t)).as("t%d in %s", t, Arrays.toString(m))
                        .isEqualTo(rule.isEnabled(m, t));
                if (rule.isEnabled(m, t)) {
                    long[] next = m.clone();
                    rule.fireInPlace(next, t);
                    expectedTransitions.add(t);
                    expectedSuccessors.add(next);
                }
            }
            int at = r.nextInt(3) == 0 ? 0 : transitions - expectedTransitions.size();
            long[] buffer = new long[(at + transitions) * words];
            int[] ts = new int[at + transitions];
            int k = compiled.successors(m, buffer, ts, at);
            assertThat(m).as("marking left alone").isEqualTo(before);
            assertThat(k).isEqualTo(expectedTransitions.size());
            for (int j = 0; j < k; j++) {
                assertThat(ts[at + j]).isEqualTo(expectedTransitions.get(j));
                assertThat(Arrays.copyOfRange(buffer, (at + j) * words, (at + j + 1) * words))
                        .as("successor by t%d", ts[at + j]).isEqualTo(expectedSuccessors.get(j));
            }
            assertThat(compiled.successors(m, out, fired, 0)).isEqualTo(k);
        }
    }

    @Property(tries = 150)
    void explorationFindsTheGraphAPlainSearchThroughFiringRuleFinds(@ForAll long seed,
                                                                    @ForAll @IntRange(min = 1, max = 80) int places,
                                                                    @ForAll @IntRange(min = 1, max = 12) int transitions) {
        PetriNet net = randomNet(seed, places, transitions);
        FiringRule rule = FiringRule.of(net);
        Set<Marking> seen = new HashSet<>();
        ArrayDeque<Marking> queue = new ArrayDeque<>();
        seen.add(rule.initialMarking());
        queue.add(rule.initialMarking());
        long edges = 0;
        int cap = 5_000;
        while (!queue.isEmpty() && seen.size() <= cap) {
            Marking m = queue.poll();
            for (int t = 0; t < rule.transitionCount(); t++) {
                if (rule.isEnabled(m, t)) {
                    edges++;
                    Marking next = rule.fire(m, t);
                    if (seen.add(next)) {
                        queue.add(next);
                    }
                }
            }
        }
        StateSpace g = StateSpace.explore(new BinarySemantics(rule), new Limits(cap + 1L, 1L << 28));
        if (seen.size() > cap) {
            assertThat(g.complete()).isFalse();
            return;
        }
        assertThat(g.complete()).isTrue();
        assertThat(g.stateCount()).isEqualTo(seen.size());
        assertThat(g.edgeCount()).isEqualTo(edges);
        long[] words = new long[rule.words()];
        Set<Marking> found = new HashSet<>();
        for (int s = 0; s < g.stateCount(); s++) {
            g.marking(s, words);
            found.add(Marking.fromWords(rule.placeCount(), words));
            for (int e = g.edgeBegin(s); e < g.edgeEnd(s); e++) {
                long[] target = new long[rule.words()];
                g.marking(g.edgeTarget(e), target);
                long[] fired = words.clone();
                assertThat(rule.isEnabled(fired, g.edgeTransition(e))).isTrue();
                rule.fireInPlace(fired, g.edgeTransition(e));
                assertThat(target).isEqualTo(fired);
            }
        }
        assertThat(found).isEqualTo(seen);
    }
}
