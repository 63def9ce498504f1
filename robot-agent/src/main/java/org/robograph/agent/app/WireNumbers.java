package org.robograph.agent.app;

/**
 * The resolution poses and velocities go out with on the bus: 1e-4 (0.1 mm, 0.1 mrad, 0.1 mm/s; the
 * encoders' resolution is 0.1 mm). A double printed in full takes 17 digits that no consumer can use and
 * that every receiver (and the broker's schema check) has to parse.
 */
public final class WireNumbers {
    private WireNumbers() {
    }

    /** {@code v} rounded to 1e-4. */
    public static double fine(double v) {
        return Math.round(v * 1e4) / 1e4;
    }
}
