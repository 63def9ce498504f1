package org.robograph.sim.world;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Optional;
import org.robograph.sim.kinematics.DriveLimits;
import org.robograph.sim.kinematics.Pose;

/**
 * The running simulation: a {@link World}, its actors at the current time, robots and obstacles
 * added at run time. Deterministic and single-threaded: nothing moves except in
 * {@link #step(double)}, which advances the script time and every robot by its wheel speeds,
 * stopping a robot at contact with a wall, an obstacle or a person and pressing its bumper.
 */
public final class SimWorld {
    private final World world;
    private final List<Segment> walls;
    private final List<Obstacle> obstacles = new ArrayList<>();
    private final List<SimRobot> robots = new ArrayList<>();
    private final List<ActorState> actors = new ArrayList<>();
    private double time;
    private long steps;

    /** A person or intruder at the current time. */
    public record ActorState(ScriptedActor actor, Vec2 position) {
        public String name() {
            return actor.name();
        }

        public double radius() {
            return actor.radius();
        }
    }

    /** A round obstacle placed at run time (fault injection: something on the path). */
    public record Obstacle(Vec2 center, double radius) {
    }

    public SimWorld(World world) {
        this.world = world;
        this.walls = new ArrayList<>(world.walls());
        for (ScriptedActor a : world.actors()) {
            actors.add(new ActorState(a, a.positionAt(0)));
        }
    }

    public World world() {
        return world;
    }

    /** Simulated seconds since start. */
    public double time() {
        return time;
    }

    public long steps() {
        return steps;
    }

    public SimRobot addRobot(String name, Pose start, double radius, DriveLimits limits) {
        if (robot(name).isPresent()) {
            throw new IllegalArgumentException("robot '" + name + "' already exists");
        }
        SimRobot r = new SimRobot(name, radius, limits, start);
        robots.add(r);
        return r;
    }

    /** A robot of the default size (radius 0.25 m) and limits, at {@code start}. */
    public SimRobot addRobot(String name, Pose start) {
        return addRobot(name, start, 0.25, DriveLimits.DEFAULT);
    }

    /** A robot at a named point of the map, facing its heading. */
    public SimRobot addRobotAt(String name, String point) {
        NamedPoint p = world.point(point).orElseThrow(() -> new IllegalArgumentException(
                "world '" + world.name() + "' has no point '" + point + "'"));
        return addRobot(name, new Pose(p.position().x(), p.position().y(), p.heading()));
    }

    public Optional<SimRobot> robot(String name) {
        return robots.stream().filter(r -> r.name().equals(name)).findFirst();
    }

    public List<SimRobot> robots() {
        return Collections.unmodifiableList(robots);
    }

    /** Walls, including doors cut out and walls added at run time. */
    public List<Segment> walls() {
        return Collections.unmodifiableList(walls);
    }

    public List<Obstacle> obstacles() {
        return Collections.unmodifiableList(obstacles);
    }

    public List<ActorState> actors() {
        return Collections.unmodifiableList(actors);
    }

    public void addWall(Segment wall) {
        walls.add(wall);
    }

    public Obstacle addObstacle(Vec2 center, double radius) {
        Obstacle o = new Obstacle(center, radius);
        obstacles.add(o);
        return o;
    }

    public void removeObstacle(Obstacle o) {
        obstacles.remove(o);
    }

    /** Advances the world by {@code dt} seconds: actors along their scripts, then every robot. */
    public void step(double dt) {
        if (!(dt > 0)) {
            throw new IllegalArgumentException("step must be positive, got " + dt);
        }
        time += dt;
        steps++;
        for (int i = 0; i < actors.size(); i++) {
            ScriptedActor a = actors.get(i).actor();
            actors.set(i, new ActorState(a, a.positionAt(time)));
        }
        for (SimRobot r : robots) {
            stepRobot(r, dt);
        }
    }

    /** Runs {@code seconds} of simulated time in fixed steps of {@code dt}. */
    public void run(double seconds, double dt) {
        long n = Math.round(seconds / dt);
        for (long i = 0; i < n; i++) {
            step(dt);
        }
    }

    private void stepRobot(SimRobot r, double dt) {
        var drive = r.drive();
        drive.accelerate(dt);
        Pose start = drive.pose();
        Pose end = drive.poseAfter(dt);
        Optional<Vec2> hit = contact(end, r);
        if (hit.isEmpty()) {
            drive.moveTo(end, dt);
            r.contact(0);
            return;
        }
        if (contact(start, r).isPresent()) {
            // already touching (placed so): moving away is allowed, pushing further is not
            if (clearance(end, r) > clearance(start, r)) {
                drive.moveTo(end, dt);
            } else {
                drive.block();
            }
            r.contact(bumperFor(drive.pose(), hit.get()));
            return;
        }
        // cut the step at the last collision-free fraction (bisection), then block the wheels
        double lo = 0;
        double hi = 1;
        Pose best = start;
        for (int i = 0; i < 20; i++) {
            double mid = (lo + hi) / 2;
            Pose p = drive.poseAfter(dt * mid);
            if (contact(p, r).isEmpty()) {
                lo = mid;
                best = p;
            } else {
                hi = mid;
            }
        }
        drive.moveTo(best, dt * lo);
        drive.block();
        r.contact(bumperFor(best, hit.get()));
    }

    /** The point of contact if a robot of this size at {@code p} overlaps anything. */
    private Optional<Vec2> contact(Pose p, SimRobot self) {
        Vec2 c = new Vec2(p.x(), p.y());
        double rad = self.radius();
        for (Segment s : walls) {
            Vec2 q = s.closestPoint(c);
            if (q.distanceTo(c) < rad) {
                return Optional.of(q);
            }
        }
        for (ActorState a : actors) {
            if (a.position().distanceTo(c) < rad + a.radius()) {
                return Optional.of(a.position());
            }
        }
        for (Obstacle o : obstacles) {
            if (o.center().distanceTo(c) < rad + o.radius()) {
                return Optional.of(o.center());
            }
        }
        for (SimRobot other : robots) {
            if (other != self && other.position().distanceTo(c) < rad + other.radius()) {
                return Optional.of(other.position());
            }
        }
        return Optional.empty();
    }

    /** Smallest gap between the robot's circle at {@code p} and anything (negative when overlapping). */
    private double clearance(Pose p, SimRobot self) {
        Vec2 c = new Vec2(p.x(), p.y());
        double gap = Double.POSITIVE_INFINITY;
        for (Segment s : walls) {
            gap = Math.min(gap, s.distanceTo(c) - self.radius());
        }
        for (ActorState a : actors) {
            gap = Math.min(gap, a.position().distanceTo(c) - a.radius() - self.radius());
        }
        for (Obstacle o : obstacles) {
            gap = Math.min(gap, o.center().distanceTo(c) - o.radius() - self.radius());
        }
        for (SimRobot other : robots) {
            if (other != self) {
                gap = Math.min(gap, other.position().distanceTo(c) - other.radius() - self.radius());
            }
        }
        return gap;
    }

    private static int bumperFor(Pose p, Vec2 contactPoint) {
        double bearing = Pose.normalize(Math.atan2(contactPoint.y() - p.y(), contactPoint.x() - p.x()) - p.heading());
        double a = Math.abs(bearing);
        int bumper;
        if (a <= Math.PI / 4) {
            bumper = SimRobot.BUMPER_FRONT;
        } else if (a >= 3 * Math.PI / 4) {
            bumper = SimRobot.BUMPER_REAR;
        } else {
            bumper = bearing > 0 ? SimRobot.BUMPER_LEFT : SimRobot.BUMPER_RIGHT;
        }
        return 1 << bumper;
    }
}
