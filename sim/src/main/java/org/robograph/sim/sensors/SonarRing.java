package org.robograph.sim.sensors;

import java.util.Random;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.SimWorld;

/**
 * A ring of {@code count} sonars evenly spaced around the robot (sensor 0 facing forward,
 * counter-clockwise), mounted at {@code mountRadius}. Each sonar's cone is approximated by
 * {@code raysPerCone} rays across its full opening angle; the nearest echo wins, as with a real
 * sonar. Readings get seeded Gaussian noise; no echo within range reads as infinity.
 */
public final class SonarRing {
    private final int count;
    private final double mountRadius;
    private final double coneAngle;
    private final int raysPerCone;
    private final double maxRange;
    private final double noiseSigma;
    private final Random random;

    public SonarRing(int count, double mountRadius, double coneAngle, int raysPerCone, double maxRange,
                     double noiseSigma, long seed) {
        if (count < 1 || raysPerCone < 1 || !(maxRange > 0) || noiseSigma < 0) {
            throw new IllegalArgumentException("bad sonar ring: " + count + " sensors, " + raysPerCone
                    + " rays per cone, range " + maxRange + " m, noise " + noiseSigma + " m");
        }
        this.count = count;
        this.mountRadius = mountRadius;
        this.coneAngle = coneAngle;
        this.raysPerCone = raysPerCone;
        this.maxRange = maxRange;
        this.noiseSigma = noiseSigma;
        this.random = new Random(seed);
    }

    /** 16 sonars at 0.25 m, 15 degree cones (5 rays), 5 m range, 1 cm noise. */
    public static SonarRing standard(long seed) {
        return new SonarRing(16, 0.25, Math.toRadians(15), 5, 5.0, 0.01, seed);
    }

    public int count() {
        return count;
    }

    public double maxRange() {
        return maxRange;
    }

    /** The direction of sensor {@code i} relative to the robot's heading. */
    public double sensorAngle(int i) {
        return 2 * Math.PI * i / count;
    }

    /** One reading per sensor, metres from the sensor face; infinity for no echo. */
    public double[] read(SimWorld world, Pose pose) {
        double[] out = new double[count];
        var walls = RayCaster.wallsNear(world, pose.x(), pose.y(), maxRange + mountRadius);
        for (int i = 0; i < count; i++) {
            double axis = pose.heading() + sensorAngle(i);
            double ox = pose.x() + mountRadius * Math.cos(axis);
            double oy = pose.y() + mountRadius * Math.sin(axis);
            double best = Double.POSITIVE_INFINITY;
            for (int k = 0; k < raysPerCone; k++) {
                double offset = raysPerCone == 1 ? 0 : coneAngle * ((double) k / (raysPerCone - 1) - 0.5);
                best = Math.min(best, RayCaster.cast(world, walls, ox, oy, axis + offset, maxRange, true));
            }
            if (Double.isFinite(best)) {
                best = Math.max(0, best + noiseSigma * random.nextGaussian());
            }
            out[i] = best;
        }
        return out;
    }

    /** The same readings in millimetres for the device protocol; 0xFFFF for no echo. */
    public int[] readMillimetres(SimWorld world, Pose pose) {
        double[] m = read(world, pose);
        int[] mm = new int[m.length];
        for (int i = 0; i < m.length; i++) {
            mm[i] = Double.isFinite(m[i]) ? (int) Math.min(0xFFFE, Math.round(m[i] * 1000)) : 0xFFFF;
        }
        return mm;
    }
}
