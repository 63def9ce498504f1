package org.robograph.sim.kinematics;

/**
 * The physical limits of a differential-drive base.
 *
 * @param trackWidth distance between the wheels, m
 * @param maxWheelSpeed per wheel, m/s
 * @param maxWheelAcceleration per wheel, m/s^2
 */
public record DriveLimits(double trackWidth, double maxWheelSpeed, double maxWheelAcceleration) {
    /** The simulated robot of the paper: 0.4 m track, 0.8 m/s, 1.0 m/s^2. */
    public static final DriveLimits DEFAULT = new DriveLimits(0.4, 0.8, 1.0);

    public DriveLimits {
        if (!(trackWidth > 0) || !(maxWheelSpeed > 0) || !(maxWheelAcceleration > 0)) {
            throw new IllegalArgumentException("drive limits must be positive: track " + trackWidth
                    + " m, speed " + maxWheelSpeed + " m/s, acceleration " + maxWheelAcceleration + " m/s^2");
        }
    }
}
