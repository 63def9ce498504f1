package org.robograph.sim.kinematics;

/**
 * The state of a differential-drive base: pose, commanded and actual wheel speeds, travelled
 * wheel distance, injected stalls. Commanded speeds are clamped to the speed limit; actual speeds
 * follow them at most at the acceleration limit. A stalled wheel does not turn.
 *
 * <p>A step is: {@link #accelerate(double)}, then {@link #poseAfter(double)} to see where the
 * base would go, then {@link #moveTo(Pose, double)} (the world may cut the step short at a
 * collision and {@link #block()} the wheels).
 */
public final class DifferentialDrive {
    private final DriveLimits limits;
    private Pose pose;
    private double commandLeft;
    private double commandRight;
    private double left;
    private double right;
    private double distanceLeft;
    private double distanceRight;
    private boolean stalledLeft;
    private boolean stalledRight;

    public DifferentialDrive(DriveLimits limits, Pose start) {
        this.limits = limits;
        this.pose = start;
    }

    /** Sets the wheel speed set-points, m/s, clamped to the speed limit. */
    public void command(double leftSpeed, double rightSpeed) {
        commandLeft = clamp(leftSpeed, limits.maxWheelSpeed());
        commandRight = clamp(rightSpeed, limits.maxWheelSpeed());
    }

    /** Injects or clears a stall of one wheel. */
    public void setStalled(Wheel wheel, boolean stalled) {
        if (wheel == Wheel.LEFT) {
            stalledLeft = stalled;
        } else {
            stalledRight = stalled;
        }
    }

    public boolean isStalled(Wheel wheel) {
        return wheel == Wheel.LEFT ? stalledLeft : stalledRight;
    }

    /** Moves the actual wheel speeds towards the set-points for {@code dt} seconds. */
    public void accelerate(double dt) {
        double dv = limits.maxWheelAcceleration() * dt;
        left = stalledLeft ? 0 : approach(left, commandLeft, dv);
        right = stalledRight ? 0 : approach(right, commandRight, dv);
    }

    /** Where the base would be after {@code dt} seconds at the current wheel speeds. */
    public Pose poseAfter(double dt) {
        return integrate(pose, left, right, limits.trackWidth(), dt);
    }

    /** Accepts a step of {@code dt} seconds that ended at {@code next}. */
    public void moveTo(Pose next, double dt) {
        distanceLeft += left * dt;
        distanceRight += right * dt;
        pose = next;
    }

    /** The wheels are blocked (collision): both actual speeds drop to zero. */
    public void block() {
        left = 0;
        right = 0;
    }

    /** Places the base without moving the wheels. */
    public void teleport(Pose p) {
        pose = p;
    }

    /**
     * Exact integration of a differential drive over {@code dt}: a straight line when the wheel
     * speeds are equal, else an arc about the instantaneous centre of rotation.
     */
    public static Pose integrate(Pose p, double vl, double vr, double track, double dt) {
        double v = (vl + vr) / 2;
        double w = (vr - vl) / track;
        if (Math.abs(w) < 1e-9) {
            return new Pose(p.x() + v * dt * Math.cos(p.heading()), p.y() + v * dt * Math.sin(p.heading()), p.heading());
        }
        double h1 = p.heading() + w * dt;
        double r = v / w;
        return new Pose(p.x() + r * (Math.sin(h1) - Math.sin(p.heading())),
                p.y() - r * (Math.cos(h1) - Math.cos(p.heading())), h1);
    }

    public Pose pose() {
        return pose;
    }

    public DriveLimits limits() {
        return limits;
    }

    public double speed(Wheel wheel) {
        return wheel == Wheel.LEFT ? left : right;
    }

    public double commanded(Wheel wheel) {
        return wheel == Wheel.LEFT ? commandLeft : commandRight;
    }

    /** Wheel travel since start, m (negative when driven backwards). */
    public double distance(Wheel wheel) {
        return wheel == Wheel.LEFT ? distanceLeft : distanceRight;
    }

    /** Forward speed of the base, m/s. */
    public double linearSpeed() {
        return (left + right) / 2;
    }

    /** Turn rate of the base, rad/s. */
    public double angularSpeed() {
        return (right - left) / limits.trackWidth();
    }

    private static double approach(double current, double target, double maxDelta) {
        double d = target - current;
        return Math.abs(d) <= maxDelta ? target : current + Math.signum(d) * maxDelta;
    }

    private static double clamp(double v, double max) {
        if (Double.isNaN(v)) {
            throw new IllegalArgumentException("wheel speed set-point is NaN");
        }
        return Math.max(-max, Math.min(max, v));
    }
}
