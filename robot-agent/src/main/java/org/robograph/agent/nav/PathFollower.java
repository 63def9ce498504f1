package org.robograph.agent.nav;

import java.util.List;

/**
 * The local controller: follows a path of waypoints (pure pursuit on a look-ahead point, turning on
 * the spot when the heading error is large) and avoids what the sonar ring sees in the corridor the
 * robot is about to sweep: it slows down in proportion to the free distance ahead and stops short of
 * an obstacle; blocked for {@link Tuning#blockedTimeout()} it gives up. Echoes beside the corridor
 * (door jambs) do not slow it, so it passes doors only a little wider than the robot. Pure: no bus,
 * no clock; the caller passes the time.
 */
public final class PathFollower {

    /** Controller settings. */
    public record Tuning(double maxSpeed, double maxTurnRate, double lookahead, double goalTolerance,
                         double turnInPlaceAngle, double stopDistance, double blockedTimeout) {
        public static final Tuning DEFAULT = new Tuning(0.5, 1.5, 0.35, 0.08, 0.7, 0.06, 5.0);
    }

    /** A body velocity, m/s and rad/s. */
    public record Command(double v, double w) {
        public static final Command STOP = new Command(0, 0);
    }

    public enum Status { FOLLOWING, REACHED, BLOCKED }

    /** One control step's result: the command, the status, the remaining distance and the free distance ahead. */
    public record Output(Command command, Status status, double distanceToGoal, double frontClearance) {
    }

    /** The sonar ring as seen by the controller: ranges (NaN for no echo), sensor directions, mount radius. */
    public record Sonar(double[] ranges, double[] angles, double mountRadius) {
        public static final Sonar NONE = new Sonar(new double[0], new double[0], 0);
    }

    private final List<Point> path;
    private final double robotRadius;
    private final Tuning tuning;
    private int index;
    private double blockedSince = Double.NaN;

    public PathFollower(List<Point> path, double robotRadius, Tuning tuning) {
        if (path.isEmpty()) {
            throw new IllegalArgumentException("empty path");
        }
        this.path = List.copyOf(path);
        this.robotRadius = robotRadius;
        this.tuning = tuning;
    }

    public Point goal() {
        return path.get(path.size() - 1);
    }

    /** The control step at {@code time} seconds for pose (x, y, theta). */
    public Output update(double x, double y, double theta, Sonar sonar, double time) {
        double toGoal = goal().distanceTo(x, y);
        double front = frontClearance(sonar);
        if (toGoal <= tuning.goalTolerance()) {
            return new Output(Command.STOP, Status.REACHED, toGoal, front);
        }
        advance(x, y);
        Point target = lookahead(x, y);
        double alpha = normalize(Math.atan2(target.y() - y, target.x() - x) - theta);
        double w = clamp(2.2 * alpha, tuning.maxTurnRate());
        double v;
        if (Math.abs(alpha) > tuning.turnInPlaceAngle()) {
            v = 0;
        } else {
            v = tuning.maxSpeed() * (1 - Math.abs(alpha) / tuning.turnInPlaceAngle() * 0.7);
            v = Math.min(v, 0.9 * toGoal + 0.04);
            v = Math.min(v, Math.max(0, 1.2 * (front - tuning.stopDistance())));
        }
        boolean blocked = Math.abs(alpha) <= tuning.turnInPlaceAngle() && front <= tuning.stopDistance() + 0.02;
        if (blocked) {
            if (Double.isNaN(blockedSince)) {
                blockedSince = time;
            } else if (time - blockedSince >= tuning.blockedTimeout()) {
                return new Output(Command.STOP, Status.BLOCKED, toGoal, front);
            }
        } else {
            blockedSince = Double.NaN;
        }
        return new Output(new Command(v, w), Status.FOLLOWING, toGoal, front);
    }

    /** Moves the progress index to the nearest waypoint within the next few. */
    private void advance(double x, double y) {
        int best = index;
        double bestD = path.get(index).distanceTo(x, y);
        for (int i = index + 1; i < Math.min(path.size(), index + 8); i++) {
            double d = path.get(i).distanceTo(x, y);
            if (d < bestD) {
                bestD = d;
                best = i;
            }
        }
        index = best;
    }

    private Point lookahead(double x, double y) {
        for (int i = index; i < path.size(); i++) {
            if (path.get(i).distanceTo(x, y) >= tuning.lookahead()) {
                return path.get(i);
            }
        }
        return goal();
    }

    /** Free distance ahead of the robot's front within its swept corridor, from the sonar echoes. */
    double frontClearance(Sonar sonar) {
        double free = Double.POSITIVE_INFINITY;
        double half = robotRadius + 0.02;
        for (int i = 0; i < sonar.ranges().length; i++) {
            double r = sonar.ranges()[i];
            if (Double.isNaN(r)) {
                continue;
            }
            double a = sonar.angles()[i];
            double d = sonar.mountRadius() + r;
            double px = d * Math.cos(a);
            double py = d * Math.sin(a);
            if (px > 0 && Math.abs(py) < half) {
                free = Math.min(free, px - Math.sqrt(Math.max(0, robotRadius * robotRadius - py * py)));
            }
        }
        return free;
    }

    private static double clamp(double v, double limit) {
        return Math.max(-limit, Math.min(limit, v));
    }

    static double normalize(double a) {
        return Math.atan2(Math.sin(a), Math.cos(a));
    }
}
