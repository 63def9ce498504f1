package org.robograph.agent.nav;

import java.util.List;

/** The static map the robot navigates on: bounds (0,0)..(width,height) and wall segments, metres. */
public record RobotMap(double width, double height, List<Wall> walls) {
    public RobotMap {
        if (!(width > 0) || !(height > 0)) {
            throw new IllegalArgumentException("map size must be positive, got " + width + " x " + height);
        }
        walls = List.copyOf(walls);
    }

    /** A wall segment from (x1, y1) to (x2, y2). */
    public record Wall(double x1, double y1, double x2, double y2) {
        public double distanceTo(double px, double py) {
            double dx = x2 - x1;
            double dy = y2 - y1;
            double len2 = dx * dx + dy * dy;
            double t = len2 == 0 ? 0 : Math.max(0, Math.min(1, ((px - x1) * dx + (py - y1) * dy) / len2));
            return Math.hypot(px - (x1 + t * dx), py - (y1 + t * dy));
        }
    }

    /** An empty rectangle with walls around it. */
    public static RobotMap box(double width, double height) {
        return new RobotMap(width, height, List.of(new Wall(0, 0, width, 0), new Wall(width, 0, width, height),
                new Wall(width, height, 0, height), new Wall(0, height, 0, 0)));
    }

    /** Distance from (px, py) to the nearest wall. */
    public double clearance(double px, double py) {
        double d = Double.POSITIVE_INFINITY;
        for (Wall w : walls) {
            d = Math.min(d, w.distanceTo(px, py));
        }
        return d;
    }
}
