package org.robograph.sim.sensors;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.ScriptedActor;
import org.robograph.sim.world.SimWorld;
import org.robograph.sim.world.Vec2;

/**
 * Detects people and intruders within a field of view and range of a sensor pose (a camera on
 * the head: pass the robot's pose turned by the head's pan). A person is seen when the line of
 * sight to their centre reaches them before any wall or obstacle.
 */
public final class PersonDetector {
    private final double fieldOfView;
    private final double range;

    /** A person seen: bearing relative to the sensor's heading (rad, + = left) and distance to the centre (m). */
    public record Detection(String name, ScriptedActor.Kind kind, double bearing, double distance, Vec2 position) {
    }

    public PersonDetector(double fieldOfView, double range) {
        if (!(fieldOfView > 0) || !(range > 0)) {
            throw new IllegalArgumentException("bad person detector: fov " + fieldOfView + " rad, range " + range + " m");
        }
        this.fieldOfView = fieldOfView;
        this.range = range;
    }

    /** 60 degrees, 6 m. */
    public static PersonDetector standard() {
        return new PersonDetector(Math.toRadians(60), 6.0);
    }

    /** Everyone visible from {@code sensor}, nearest first. */
    public List<Detection> detect(SimWorld world, Pose sensor) {
        List<Detection> out = new ArrayList<>();
        for (SimWorld.ActorState a : world.actors()) {
            double dx = a.position().x() - sensor.x();
            double dy = a.position().y() - sensor.y();
            double dist = Math.hypot(dx, dy);
            if (dist > range) {
                continue;
            }
            double bearing = Pose.normalize(Math.atan2(dy, dx) - sensor.heading());
            if (Math.abs(bearing) > fieldOfView / 2) {
                continue;
            }
            double toPerson = Math.max(0, dist - a.radius());
            double angle = Math.atan2(dy, dx);
            double blocked = RayCaster.cast(world, sensor.x(), sensor.y(), angle, toPerson, false);
            if (Double.isFinite(blocked) && blocked < toPerson) {
                continue;
            }
            out.add(new Detection(a.name(), a.actor().kind(), bearing, dist, a.position()));
        }
        out.sort(Comparator.comparingDouble(Detection::distance));
        return out;
    }
}
