package org.robograph.agent.nav;

/**
 * The map rasterised: for every cell the distance from its centre to the nearest wall, and whether a
 * robot of the inflation radius centred there would touch a wall (blocked). Cells outside the map are
 * blocked.
 */
public final class OccupancyGrid {
    private final double resolution;
    private final int cols;
    private final int rows;
    private final double inflation;
    private final float[] clearance;

    private OccupancyGrid(double resolution, int cols, int rows, double inflation, float[] clearance) {
        this.resolution = resolution;
        this.cols = cols;
        this.rows = rows;
        this.inflation = inflation;
        this.clearance = clearance;
    }

    /** Rasterises {@code map} at {@code resolution} m per cell, blocking cells closer than {@code inflation} to a wall. */
    public static OccupancyGrid of(RobotMap map, double resolution, double inflation) {
        if (!(resolution > 0)) {
            throw new IllegalArgumentException("resolution must be positive, got " + resolution);
        }
        int cols = (int) Math.ceil(map.width() / resolution);
        int rows = (int) Math.ceil(map.height() / resolution);
        float[] c = new float[cols * rows];
        for (int r = 0; r < rows; r++) {
            for (int q = 0; q < cols; q++) {
                c[r * cols + q] = (float) map.clearance((q + 0.5) * resolution, (r + 0.5) * resolution);
            }
        }
        return new OccupancyGrid(resolution, cols, rows, inflation, c);
    }

    public double resolution() {
        return resolution;
    }

    public int cols() {
        return cols;
    }

    public int rows() {
        return rows;
    }

    public double inflation() {
        return inflation;
    }

    public boolean inside(int col, int row) {
        return col >= 0 && row >= 0 && col < cols && row < rows;
    }

    public boolean blocked(int col, int row) {
        return !inside(col, row) || clearance[row * cols + col] < inflation;
    }

    /** Distance from the cell's centre to the nearest wall, 0 outside the map. */
    public double clearance(int col, int row) {
        return inside(col, row) ? clearance[row * cols + col] : 0;
    }

    public int col(double x) {
        return (int) Math.floor(x / resolution);
    }

    public int row(double y) {
        return (int) Math.floor(y / resolution);
    }

    public Point centre(int col, int row) {
        return new Point((col + 0.5) * resolution, (row + 0.5) * resolution);
    }

    public boolean blocked(Point p) {
        return blocked(col(p.x()), row(p.y()));
    }

    /**
     * The last few grids made, by map, resolution and inflation: a grid is immutable, and rasterising a
     * large map costs a CPU second, which fifty robots of one process on the same map need not pay each.
     */
    public static final class Cache {
        private record Key(RobotMap map, double resolution, double inflation) {
        }

        private final java.util.Map<Key, OccupancyGrid> grids;

        public Cache(int size) {
            this.grids = new java.util.LinkedHashMap<>(16, 0.75f, true) {
                @Override
                protected boolean removeEldestEntry(java.util.Map.Entry<Key, OccupancyGrid> eldest) {
                    return size() > size;
                }
            };
        }

        /** Like {@link OccupancyGrid#of}, made once per distinct arguments while they stay in the cache. */
        public synchronized OccupancyGrid of(RobotMap map, double resolution, double inflation) {
            return grids.computeIfAbsent(new Key(map, resolution, inflation), k -> OccupancyGrid.of(map, resolution, inflation));
        }
    }
}
