package org.robograph.agent.nav;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import java.util.PriorityQueue;

/**
 * A* on an {@link OccupancyGrid} (8-connected, octile heuristic, no corner cutting) with a cost that
 * keeps the path away from walls where there is room, so that it runs through the middle of narrow
 * doors. A goal inside an obstacle is replaced by the nearest free cell within {@link #GOAL_SNAP}; a
 * start inside one (the robot touching a wall) by the nearest free cell within the same distance.
 * The path is thinned to waypoints about {@link #WAYPOINT_SPACING} apart, ending exactly at the goal.
 */
public final class AStarPlanner {
    public static final double GOAL_SNAP = 1.0;
    public static final double WAYPOINT_SPACING = 0.2;
    /** Extra cost per cell for clearance below this distance (m) beyond the inflation. */
    private static final double COMFORT = 0.5;
    private static final double WALL_COST = 6.0;

    private final OccupancyGrid grid;

    public AStarPlanner(OccupancyGrid grid) {
        this.grid = grid;
    }

    public OccupancyGrid grid() {
        return grid;
    }

    public Plan plan(Point start, Point goal) {
        Optional<int[]> s = nearestFree(grid.col(start.x()), grid.row(start.y()));
        if (s.isEmpty()) {
            return Plan.none("start (" + fmt(start) + ") is not in free space");
        }
        int gc = grid.col(goal.x());
        int gr = grid.row(goal.y());
        boolean exact = !grid.blocked(gc, gr);
        Optional<int[]> g = exact ? Optional.of(new int[] {gc, gr}) : nearestFree(gc, gr);
        if (g.isEmpty()) {
            return Plan.none("goal (" + fmt(goal) + ") is inside an obstacle, no free point within " + GOAL_SNAP + " m");
        }
        List<int[]> cells = search(s.get(), g.get());
        if (cells == null) {
            return Plan.none("goal (" + fmt(goal) + ") is unreachable from (" + fmt(start) + ")");
        }
        List<Point> path = thin(cells, exact ? goal : grid.centre(g.get()[0], g.get()[1]));
        double len = 0;
        Point prev = start;
        for (Point p : path) {
            len += prev.distanceTo(p);
            prev = p;
        }
        Optional<String> reason = exact ? Optional.empty()
                : Optional.of("goal (" + fmt(goal) + ") is inside an obstacle; planned to the nearest free point "
                        + fmt(path.get(path.size() - 1)));
        return new Plan(true, exact, path, len, reason);
    }

    private static String fmt(Point p) {
        return String.format(java.util.Locale.ROOT, "%.2f, %.2f", p.x(), p.y());
    }

    private Optional<int[]> nearestFree(int col, int row) {
        if (!grid.blocked(col, row)) {
            return Optional.of(new int[] {col, row});
        }
        int reach = (int) Math.ceil(GOAL_SNAP / grid.resolution());
        int[] best = null;
        double bestD = Double.POSITIVE_INFINITY;
        for (int dr = -reach; dr <= reach; dr++) {
            for (int dc = -reach; dc <= reach; dc++) {
                double d = Math.hypot(dc, dr);
                if (d <= reach && d < bestD && !grid.blocked(col + dc, row + dr)) {
                    bestD = d;
                    best = new int[] {col + dc, row + dr};
                }
            }
        }
        return Optional.ofNullable(best);
    }

    private double cellCost(int col, int row) {
        double spare = grid.clearance(col, row) - grid.inflation();
        return spare >= COMFORT ? 0 : WALL_COST * (COMFORT - spare) / COMFORT;
    }

    /**
     * Search state kept between plans, per thread (the agents' few workers): on a 200 m map a plan would
     * otherwise allocate 5 MB of arrays (G1 puts them straight into the old generation), and fifty
     * navigators planning every few seconds made most of a fleet's garbage and its longest GC pauses. A
     * cell's entries count only when its stamp is the current search's.
     */
    private static final class Scratch {
        double[] g = new double[0];
        int[] parent = new int[0];
        int[] seen = new int[0];
        int[] done = new int[0];
        int run;

        void ensure(int n) {
            if (g.length < n || run == Integer.MAX_VALUE) {
                g = new double[n];
                parent = new int[n];
                seen = new int[n];
                done = new int[n];
                run = 0;
            }
        }
    }

    private static final ThreadLocal<Scratch> SCRATCH = ThreadLocal.withInitial(Scratch::new);

    private List<int[]> search(int[] start, int[] goal) {
        int cols = grid.cols();
        int n = cols * grid.rows();
        Scratch w = SCRATCH.get();
        w.ensure(n);
        double[] g = w.g;
        int[] parent = w.parent;
        int[] seen = w.seen;
        int[] done = w.done;
        int id = ++w.run;
        int s = start[1] * cols + start[0];
        int t = goal[1] * cols + goal[0];
        g[s] = 0;
        seen[s] = id;
        parent[s] = -1;
        PriorityQueue<double[]> open = new PriorityQueue<>((a, b) -> Double.compare(a[0], b[0]));
        open.add(new double[] {h(start[0], start[1], goal), s});
        int[][] moves = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
        while (!open.isEmpty()) {
            int cur = (int) open.poll()[1];
            if (done[cur] == id) {
                continue;
            }
            if (cur == t) {
                List<int[]> cells = new ArrayList<>();
                for (int c = cur; c != -1; c = parent[c]) {
                    cells.add(new int[] {c % cols, c / cols});
                }
                Collections.reverse(cells);
                return cells;
            }
            done[cur] = id;
            int cc = cur % cols;
            int cr = cur / cols;
            for (int[] m : moves) {
                int nc = cc + m[0];
                int nr = cr + m[1];
                if (grid.blocked(nc, nr)) {
                    continue;
                }
                boolean diagonal = m[0] != 0 && m[1] != 0;
                if (diagonal && (grid.blocked(cc + m[0], cr) || grid.blocked(cc, cr + m[1]))) {
                    continue;
                }
                int next = nr * cols + nc;
                double step = (diagonal ? Math.sqrt(2) : 1) * (1 + cellCost(nc, nr));
                double cost = g[cur] + step;
                if (seen[next] != id || cost < g[next]) {
                    g[next] = cost;
                    seen[next] = id;
                    parent[next] = cur;
                    open.add(new double[] {cost + h(nc, nr, goal), next});
                }
            }
        }
        return null;
    }

    private static double h(int c, int r, int[] goal) {
        int dx = Math.abs(c - goal[0]);
        int dy = Math.abs(r - goal[1]);
        return Math.max(dx, dy) + (Math.sqrt(2) - 1) * Math.min(dx, dy);
    }

    private List<Point> thin(List<int[]> cells, Point end) {
        List<Point> out = new ArrayList<>();
        ArrayDeque<Point> pts = new ArrayDeque<>();
        for (int[] c : cells) {
            pts.add(grid.centre(c[0], c[1]));
        }
        Point last = pts.peekFirst();
        for (Point p : pts) {
            if (p.distanceTo(last) >= WAYPOINT_SPACING) {
                out.add(p);
                last = p;
            }
        }
        if (!out.isEmpty() && out.get(out.size() - 1).distanceTo(end) < WAYPOINT_SPACING / 2) {
            out.remove(out.size() - 1);
        }
        out.add(end);
        return out;
    }
}
