package org.robograph.sim.kinematics;

/**
 * A planar pose: position in metres, heading in radians (0 along +x, counter-clockwise),
 * normalised to (-pi, pi].
 */
public record Pose(double x, double y, double heading) {
    public Pose {
        heading = normalize(heading);
    }

    public static double normalize(double a) {
        double r = Math.IEEEremainder(a, 2 * Math.PI);
        return r <= -Math.PI ? r + 2 * Math.PI : r;
    }

    public double distanceTo(double px, double py) {
        return Math.hypot(px - x, py - y);
    }
}
