package org.robograph.bench.fleet;

import java.util.ArrayList;
import java.util.List;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.Segment;
import org.robograph.sim.world.Vec2;
import org.robograph.sim.world.World;

/**
 * A world for N robots that do not meet: a row of N square cells ({@link #CELL} m), each closed by walls,
 * with three patrol points per cell, so that the surveillance scenario gives robot i the points of cell i
 * (it splits the patrol points west to east). The dock is in the first cell.
 */
final class BenchWorld {
    static final double CELL = 4.0;

    private BenchWorld() {
    }

    static World cells(int n) {
        if (n < 1) {
            throw new IllegalArgumentException("at least one robot, got " + n);
        }
        double w = n * CELL;
        List<Segment> walls = new ArrayList<>();
        walls.add(new Segment(new Vec2(0, 0), new Vec2(w, 0)));
        walls.add(new Segment(new Vec2(w, 0), new Vec2(w, CELL)));
        walls.add(new Segment(new Vec2(w, CELL), new Vec2(0, CELL)));
        walls.add(new Segment(new Vec2(0, CELL), new Vec2(0, 0)));
        List<NamedPoint> points = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double x0 = i * CELL;
            if (i > 0) {
                walls.add(new Segment(new Vec2(x0, 0), new Vec2(x0, CELL)));
            }
            points.add(new NamedPoint("c" + (i + 1) + "_a", NamedPoint.Kind.PATROL, new Vec2(x0 + 1, 1), 0));
            points.add(new NamedPoint("c" + (i + 1) + "_b", NamedPoint.Kind.PATROL, new Vec2(x0 + 3, 1.2), 0));
            points.add(new NamedPoint("c" + (i + 1) + "_c", NamedPoint.Kind.PATROL, new Vec2(x0 + 2, 3), 0));
        }
        points.add(new NamedPoint("dock", NamedPoint.Kind.DOCK, new Vec2(0.7, 3.3), Math.PI / 2));
        return new World("bench-cells-" + n, w, CELL, walls, List.of(), points, List.of());
    }
}
