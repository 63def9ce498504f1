package org.robograph.agent.control;

import java.util.Comparator;
import java.util.List;
import java.util.Optional;

/** Which way to turn the head: towards the nearest detected person, within the pan limit. Pure. */
public final class FaceTarget {
    public static final double PAN_LIMIT_DEG = 150;

    private FaceTarget() {
    }

    /** A detected person: bearing from the robot's heading (rad, + = left), distance (m). */
    public record Person(String name, double bearing, double distance) {
    }

    /** The person to face and the pan angle in degrees; empty when nobody is detected. */
    public record Aim(Person person, double panDegrees) {
    }

    public static Optional<Aim> aim(List<Person> people) {
        return people.stream().min(Comparator.comparingDouble(Person::distance)).map(p -> {
            double deg = Math.toDegrees(Math.atan2(Math.sin(p.bearing()), Math.cos(p.bearing())));
            return new Aim(p, Math.max(-PAN_LIMIT_DEG, Math.min(PAN_LIMIT_DEG, deg)));
        });
    }
}
