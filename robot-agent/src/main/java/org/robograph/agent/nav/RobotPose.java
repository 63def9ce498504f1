package org.robograph.agent.nav;

/** A pose on the map: metres and radians (counter-clockwise from +x). */
public record RobotPose(double x, double y, double theta) {
    public Point point() {
        return new Point(x, y);
    }
}
