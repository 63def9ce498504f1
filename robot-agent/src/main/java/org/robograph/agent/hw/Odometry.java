package org.robograph.agent.hw;

/**
 * Dead reckoning from cumulative wheel encoder counts (differences of consecutive counts, so
 * wrapping is harmless). Pose in the odometry frame, which starts at (0, 0, 0).
 */
public final class Odometry {
    private final RobotGeometry geometry;
    private boolean started;
    private int lastLeft;
    private int lastRight;
    private double lastTime;
    private double x;
    private double y;
    private double theta;
    private double v;
    private double w;

    public Odometry(RobotGeometry geometry) {
        this.geometry = geometry;
    }

    /** Takes counts read at {@code time} (seconds). */
    public void update(int leftTicks, int rightTicks, double time) {
        if (!started) {
            started = true;
            lastLeft = leftTicks;
            lastRight = rightTicks;
            lastTime = time;
            return;
        }
        double dl = (leftTicks - lastLeft) / geometry.ticksPerMetre();
        double dr = (rightTicks - lastRight) / geometry.ticksPerMetre();
        lastLeft = leftTicks;
        lastRight = rightTicks;
        double ds = (dl + dr) / 2;
        double dth = (dr - dl) / geometry.trackWidth();
        double mid = theta + dth / 2;
        x += ds * Math.cos(mid);
        y += ds * Math.sin(mid);
        theta = normalize(theta + dth);
        double dt = time - lastTime;
        lastTime = time;
        if (dt > 1e-6) {
            v = ds / dt;
            w = dth / dt;
        }
    }

    public boolean started() {
        return started;
    }

    public double x() {
        return x;
    }

    public double y() {
        return y;
    }

    public double theta() {
        return theta;
    }

    public double v() {
        return v;
    }

    public double w() {
        return w;
    }

    public static double normalize(double a) {
        return Math.atan2(Math.sin(a), Math.cos(a));
    }
}
