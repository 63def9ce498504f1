package org.robograph.sim.sensors;

import java.util.Random;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.SimWorld;

/**
 * A 2D laser scanner at the robot's centre: {@code beams} rays evenly over {@code fieldOfView}
 * centred on the heading (first beam rightmost), with seeded Gaussian noise; no return within range
 * reads as infinity.
 */
public final class LaserScanner {
    private final int beams;
    private final double fieldOfView;
    private final double maxRange;
    private final double noiseSigma;
    private final Random random;

    public LaserScanner(int beams, double fieldOfView, double maxRange, double noiseSigma, long seed) {
        if (beams < 2 || !(fieldOfView > 0) || !(maxRange > 0) || noiseSigma < 0) {
            throw new IllegalArgumentException("bad laser: " + beams + " beams, fov " + fieldOfView
                    + " rad, range " + maxRange + " m, noise " + noiseSigma + " m");
        }
        this.beams = beams;
        this.fieldOfView = fieldOfView;
        this.maxRange = maxRange;
        this.noiseSigma = noiseSigma;
        this.random = new Random(seed);
    }

    /** 181 beams over 180 degrees, 8 m, 1 cm noise. */
    public static LaserScanner standard(long seed) {
        return new LaserScanner(181, Math.PI, 8.0, 0.01, seed);
    }

    /** Angle of beam {@code i} relative to the heading. */
    public double beamAngle(int i) {
        return -fieldOfView / 2 + fieldOfView * i / (beams - 1);
    }

    public double[] scan(SimWorld world, Pose pose) {
        double[] out = new double[beams];
        for (int i = 0; i < beams; i++) {
            double r = RayCaster.cast(world, pose.x(), pose.y(), pose.heading() + beamAngle(i), maxRange, true);
            out[i] = Double.isFinite(r) ? Math.max(0, r + noiseSigma * random.nextGaussian()) : r;
        }
        return out;
    }
}
