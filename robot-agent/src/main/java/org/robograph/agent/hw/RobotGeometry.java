package org.robograph.agent.hw;

/**
 * The robot's body as the agent knows it: radius (m), wheel track (m), encoder ticks per metre of
 * wheel travel, wheel speed limit (m/s), number of sonars in the ring and their mount radius (m).
 */
public record RobotGeometry(double radius, double trackWidth, double ticksPerMetre, double maxWheelSpeed,
                            int sonarCount, double sonarMountRadius) {
    /** The simulated robot: 0.25 m radius, 0.4 m track, 0.1 mm per tick, 0.8 m/s, 16 sonars on the rim. */
    public static final RobotGeometry STANDARD = new RobotGeometry(0.25, 0.4, 10_000, 0.8, 16, 0.25);

    /** Direction of sonar {@code i} relative to the heading (sensor 0 forward, counter-clockwise). */
    public double sonarAngle(int i) {
        return 2 * Math.PI * i / sonarCount;
    }
}
