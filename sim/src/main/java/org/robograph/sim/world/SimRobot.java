package org.robograph.sim.world;

import org.robograph.sim.kinematics.DifferentialDrive;
import org.robograph.sim.kinematics.DriveLimits;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.kinematics.Wheel;

/**
 * A simulated robot: a circle of {@code radius} on a differential drive, with bumpers (bit 0
 * front, 1 right, 2 rear, 3 left, as in the device protocol) and wheel encoders.
 */
public final class SimRobot {
    public static final int BUMPER_FRONT = 0;
    public static final int BUMPER_RIGHT = 1;
    public static final int BUMPER_REAR = 2;
    public static final int BUMPER_LEFT = 3;
    /** Encoder resolution: 0.1 mm of wheel travel per tick. */
    public static final double TICKS_PER_METRE = 10_000;

    private final String name;
    private final double radius;
    private final DifferentialDrive drive;
    private int bumperMask;
    private long collisions;

    SimRobot(String name, double radius, DriveLimits limits, Pose start) {
        this.name = name;
        this.radius = radius;
        this.drive = new DifferentialDrive(limits, start);
    }

    public String name() {
        return name;
    }

    public double radius() {
        return radius;
    }

    public Pose pose() {
        return drive.pose();
    }

    public Vec2 position() {
        return new Vec2(drive.pose().x(), drive.pose().y());
    }

    public DifferentialDrive drive() {
        return drive;
    }

    /** Sets wheel speed set-points, m/s. */
    public void command(double leftSpeed, double rightSpeed) {
        drive.command(leftSpeed, rightSpeed);
    }

    /** Sets a body velocity: forward m/s and turn rate rad/s. */
    public void commandVelocity(double linear, double angular) {
        double half = angular * drive.limits().trackWidth() / 2;
        drive.command(linear - half, linear + half);
    }

    /** Fault injection: the wheel stops turning. */
    public void stallWheel(Wheel wheel, boolean stalled) {
        drive.setStalled(wheel, stalled);
    }

    /**
     * A wheel is stalled when it is commanded to turn but does not: an injected stall, or the
     * robot pressed against an obstacle.
     */
    public boolean wheelStalled(Wheel wheel) {
        boolean commanded = Math.abs(drive.commanded(wheel)) > 1e-6;
        return commanded && (drive.isStalled(wheel) || bumperMask != 0) && Math.abs(drive.speed(wheel)) < 1e-6;
    }

    public int bumperMask() {
        return bumperMask;
    }

    public boolean bumperPressed() {
        return bumperMask != 0;
    }

    /** How many steps ended in a collision. */
    public long collisions() {
        return collisions;
    }

    public int encoderTicks(Wheel wheel) {
        return (int) Math.round(drive.distance(wheel) * TICKS_PER_METRE);
    }

    void contact(int mask) {
        bumperMask = mask;
        if (mask != 0) {
            collisions++;
        }
    }
}
