package org.robograph.nets.analysis;

/**
 * Liveness and "a proper ending stays reachable" from the strongly connected components of a complete
 * reachability graph, by Tarjan's algorithm without recursion. Tarjan finishes a component only after every
 * component it reaches, so one pass decides for each component whether it is bottom (no edge leaves it),
 * which transitions label its inner edges, and whether it can reach an ended marking.
 *
 * <p>A transition is live iff every bottom component has an edge labelled with it: every marking reaches a
 * bottom component, and inside one every marking reaches every other.
 */
final class GraphProperties {
    final boolean[] live;
    /** The smallest (so BFS-nearest) state from which no ended marking is reachable, or -1. */
    final int noEndingState;

    private GraphProperties(boolean[] live, int noEndingState) {
        this.live = live;
        this.noEndingState = noEndingState;
    }

    /** Ints needed per state. */
    static final int INTS_PER_STATE = 6;

    static GraphProperties of(StateSpace g, boolean[] ended) {
        int n = g.stateCount();
        int tc = g.semantics().transitionCount();
        int[] index = new int[n];
        int[] low = new int[n];
        int[] comp = new int[n];
        int[] stack = new int[n];
        int[] callStack = new int[n];
        int[] edgePos = new int[n];
        java.util.Arrays.fill(index, -1);
        java.util.Arrays.fill(comp, -1);
        boolean[] liveEverywhere = new boolean[tc];
        java.util.Arrays.fill(liveEverywhere, true);
        int[] seenIn = new int[tc];
        java.util.Arrays.fill(seenIn, -1);
        java.util.BitSet canEnd = new java.util.BitSet();
        int noEnding = -1;
        int counter = 0;
        int sp = 0;
        int components = 0;
        for (int root = 0; root < n; root++) {
            if (index[root] != -1) {
                continue;
            }
            int csp = 0;
            callStack[csp++] = root;
            index[root] = low[root] = counter++;
            edgePos[root] = g.edgeBegin(root);
            stack[sp++] = root;
            while (csp > 0) {
                int v = callStack[csp - 1];
                if (edgePos[v] < g.edgeEnd(v)) {
                    int w = g.edgeTarget(edgePos[v]++);
                    if (index[w] == -1) {
                        index[w] = low[w] = counter++;
                        edgePos[w] = g.edgeBegin(w);
                        stack[sp++] = w;
                        callStack[csp++] = w;
                    } else if (comp[w] == -1) {
                        low[v] = Math.min(low[v], index[w]);
                    }
                    continue;
                }
                csp--;
                if (csp > 0) {
                    int u = callStack[csp - 1];
                    low[u] = Math.min(low[u], low[v]);
                }
                if (low[v] != index[v]) {
                    continue;
                }
                int c = components++;
                int begin = sp;
                do {
                    begin--;
                    comp[stack[begin]] = c;
                } while (stack[begin] != v);
                boolean bottom = true;
                boolean reachesEnd = false;
                int distinct = 0;
                int smallest = Integer.MAX_VALUE;
                for (int i = begin; i < sp; i++) {
                    int s = stack[i];
                    smallest = Math.min(smallest, s);
                    reachesEnd |= ended[s];
                    for (int e = g.edgeBegin(s); e < g.edgeEnd(s); e++) {
                        int target = comp[g.edgeTarget(e)];
                        if (target != c) {
                            bottom = false;
                            reachesEnd |= canEnd.get(target);
                        } else {
                            int t = g.edgeTransition(e);
                            if (seenIn[t] != c) {
                                seenIn[t] = c;
                                distinct++;
                            }
                        }
                    }
                }
                if (bottom && distinct < tc) {
                    for (int t = 0; t < tc; t++) {
                        if (seenIn[t] != c) {
                            liveEverywhere[t] = false;
                        }
                    }
                }
                if (reachesEnd) {
                    canEnd.set(c);
                } else if (smallest < noEnding || noEnding == -1) {
                    noEnding = smallest;
                }
                sp = begin;
            }
        }
        return new GraphProperties(liveEverywhere, noEnding);
    }
}
