package org.robograph.nets.analysis;

import java.util.ArrayList;
import java.util.List;

/**
 * Semi-positive invariants by the Farkas algorithm (Fourier–Motzkin elimination with minimal-support
 * pruning): P-invariants {@code y ≥ 0, yᵀC = 0} and T-invariants {@code x ≥ 0, Cx = 0} of the incidence
 * matrix {@code C[p][t] = post(t, p) − pre(t, p)} (read and inhibitor arcs move nothing). The result is the
 * set of minimal-support semiflows, which generates all others. Elimination stops, with an incomplete
 * result, when the working set exceeds {@code maxRows}, a coefficient overflows, or the pruning work exceeds
 * a fixed budget.
 */
public final class Invariants {
    /** Default bound on the working set of the elimination. */
    public static final int DEFAULT_MAX_ROWS = 5_000;
    /** Bound on support comparisons over the whole elimination (a few seconds), so huge nets give up in time. */
    static final long MAX_WORK = 3_000_000_000L;

    private Invariants() {
    }

    /** Minimal-support semiflows and whether the computation finished. */
    public record Result(List<long[]> vectors, boolean complete) {
        public Result {
            vectors = List.copyOf(vectors);
        }
    }

    /** {@code C[p][t]} for a P/T net, normal arcs only. */
    public static long[][] incidence(PtNet net) {
        int pc = net.places().size();
        int tc = net.transitions().size();
        java.util.Map<String, Integer> pi = new java.util.HashMap<>();
        java.util.Map<String, Integer> ti = new java.util.HashMap<>();
        for (int p = 0; p < pc; p++) {
            pi.put(net.places().get(p).id(), p);
        }
        for (int t = 0; t < tc; t++) {
            ti.put(net.transitions().get(t).id(), t);
        }
        long[][] c = new long[pc][tc];
        for (PtNet.Arc a : net.arcs()) {
            if (a.kind() != org.robograph.nets.model.ArcKind.NORMAL) {
                continue;
            }
            Integer sp = pi.get(a.source());
            Integer tt = ti.get(a.target());
            if (sp != null && tt != null) {
                c[sp][tt] -= a.weight();
            } else if (ti.containsKey(a.source()) && pi.containsKey(a.target())) {
                c[pi.get(a.target())][ti.get(a.source())] += a.weight();
            }
        }
        return c;
    }

    public static Result placeInvariants(PtNet net, int maxRows) {
        return semiflows(incidence(net), maxRows);
    }

    public static Result transitionInvariants(PtNet net, int maxRows) {
        return semiflows(transpose(incidence(net), net.transitions().size()), maxRows);
    }

    static long[][] transpose(long[][] m, int cols) {
        long[][] t = new long[cols][m.length];
        for (int i = 0; i < m.length; i++) {
            for (int j = 0; j < cols; j++) {
                t[j][i] = m[i][j];
            }
        }
        return t;
    }

    /** Non-negative integer vectors {@code y} over the rows of {@code m} with {@code yᵀm = 0}, minimal supports. */
    static Result semiflows(long[][] m, int maxRows) {
        int n = m.length;
        int cols = n == 0 ? 0 : m[0].length;
        List<long[]> rows = new ArrayList<>();
        // row layout: [0, cols) the remaining combination of m's columns, [cols, cols + n) the coefficients y
        for (int i = 0; i < n; i++) {
            long[] r = new long[cols + n];
            System.arraycopy(m[i], 0, r, 0, cols);
            r[cols + i] = 1;
            rows.add(r);
        }
        boolean[] done = new boolean[cols];
        long work = 0;
        try {
            for (int step = 0; step < cols; step++) {
                int col = cheapestColumn(rows, done, cols);
                done[col] = true;
                List<long[]> pos = new ArrayList<>();
                List<long[]> neg = new ArrayList<>();
                List<long[]> next = new ArrayList<>();
                for (long[] r : rows) {
                    if (r[col] > 0) {
                        pos.add(r);
                    } else if (r[col] < 0) {
                        neg.add(r);
                    } else {
                        next.add(r);
                    }
                }
                int kept = next.size();
                for (long[] a : pos) {
                    for (long[] b : neg) {
                        long fa = -b[col];
                        long fb = a[col];
                        long[] r = new long[a.length];
                        for (int k = 0; k < r.length; k++) {
                            r[k] = Math.addExact(Math.multiplyExact(fa, a[k]), Math.multiplyExact(fb, b[k]));
                        }
                        normalise(r);
                        next.add(r);
                        if (next.size() > maxRows * 4L) {
                            return new Result(List.of(), false);
                        }
                    }
                }
                int added = next.size() - kept;
                work += (long) added * next.size() * ((n + 63) >>> 6);
                if (work > MAX_WORK) {
                    return new Result(List.of(), false);
                }
                rows = added == 0 ? next : minimalSupports(next, kept, cols, n);
                if (rows.size() > maxRows) {
                    return new Result(List.of(), false);
                }
            }
        } catch (ArithmeticException overflow) {
            return new Result(List.of(), false);
        }
        List<long[]> out = new ArrayList<>();
        for (long[] r : rows) {
            long[] y = new long[n];
            System.arraycopy(r, cols, y, 0, n);
            out.add(y);
        }
        out.sort(Invariants::compareSupport);
        return new Result(out, true);
    }

    private static int compareSupport(long[] a, long[] b) {
        for (int i = 0; i < a.length; i++) {
            boolean x = a[i] != 0;
            boolean y = b[i] != 0;
            if (x != y) {
                return x ? -1 : 1;
            }
        }
        return 0;
    }

    private static int cheapestColumn(List<long[]> rows, boolean[] done, int cols) {
        int best = -1;
        long bestCost = Long.MAX_VALUE;
        for (int c = 0; c < cols; c++) {
            if (done[c]) {
                continue;
            }
            long p = 0;
            long q = 0;
            for (long[] r : rows) {
                if (r[c] > 0) {
                    p++;
                } else if (r[c] < 0) {
                    q++;
                }
            }
            long cost = p * q - p - q;
            if (cost < bestCost) {
                bestCost = cost;
                best = c;
            }
        }
        return best;
    }

    private static void normalise(long[] r) {
        long g = 0;
        for (long v : r) {
            g = gcd(g, Math.abs(v));
        }
        if (g > 1) {
            for (int k = 0; k < r.length; k++) {
                r[k] /= g;
            }
        }
    }

    private static long gcd(long a, long b) {
        while (b != 0) {
            long t = a % b;
            a = b;
            b = t;
        }
        return a;
    }

    /**
     * Drops rows whose support of y contains another row's support (such a row can only lead to non-minimal
     * semiflows); of rows with equal supports the first stays. Rows before {@code kept} are already minimal
     * among themselves, so only pairs involving a new row are compared.
     */
    private static List<long[]> minimalSupports(List<long[]> rows, int kept, int cols, int n) {
        int words = (n + 63) >>> 6;
        long[][] sup = new long[rows.size()][words];
        for (int i = 0; i < rows.size(); i++) {
            long[] r = rows.get(i);
            for (int k = 0; k < n; k++) {
                if (r[cols + k] != 0) {
                    sup[i][k >>> 6] |= 1L << k;
                }
            }
        }
        boolean[] dropped = new boolean[rows.size()];
        for (int i = kept; i < rows.size(); i++) {
            for (int j = 0; j < rows.size() && !dropped[i]; j++) {
                if (j != i && !dropped[j] && contains(sup[i], sup[j]) && (!contains(sup[j], sup[i]) || j < i)) {
                    dropped[i] = true;
                }
            }
        }
        for (int i = 0; i < kept; i++) {
            for (int j = kept; j < rows.size() && !dropped[i]; j++) {
                if (!dropped[j] && contains(sup[i], sup[j]) && !contains(sup[j], sup[i])) {
                    dropped[i] = true;
                }
            }
        }
        List<long[]> out = new ArrayList<>(rows.size());
        for (int i = 0; i < rows.size(); i++) {
            if (!dropped[i]) {
                out.add(rows.get(i));
            }
        }
        return out;
    }

    /** Whether {@code big ⊇ small}. */
    private static boolean contains(long[] big, long[] small) {
        for (int w = 0; w < big.length; w++) {
            if ((small[w] & ~big[w]) != 0) {
                return false;
            }
        }
        return true;
    }

    /**
     * Upper bound on each place from the P-invariants ({@code min_y ⌊y·M0 / y_p⌋} over invariants covering
     * {@code p}), or -1 for a place no invariant covers.
     */
    public static long[] placeBounds(PtNet net, List<long[]> pInvariants) {
        int pc = net.places().size();
        long[] bound = new long[pc];
        java.util.Arrays.fill(bound, -1);
        for (long[] y : pInvariants) {
            long weighted = 0;
            for (int p = 0; p < pc; p++) {
                weighted += y[p] * net.places().get(p).initial();
            }
            for (int p = 0; p < pc; p++) {
                if (y[p] > 0) {
                    long b = weighted / y[p];
                    bound[p] = bound[p] < 0 ? b : Math.min(bound[p], b);
                }
            }
        }
        return bound;
    }
}
