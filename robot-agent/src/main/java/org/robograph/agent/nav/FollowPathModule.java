package org.robograph.agent.nav;

import static org.robograph.agent.app.WireNumbers.fine;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotModule;
import org.robograph.agent.app.RobotTime;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.jipc.client.Message;

/**
 * Path following ({@code robot/follow_path}): on {@code follow_path} it drives the latest
 * {@code navigator_plan} with a {@link PathFollower} at 20 Hz of robot time (a late tick is skipped, not
 * made up), publishing {@code velocity_command{v,w}}, and ends with {@code autonomous_stopped{reached, reason}}: reached at
 * the goal; not reached at the end of an inexact plan, when blocked, or on {@code stop_robot} (which
 * also stops the robot when nothing is running). Without a fresh {@code robot_pose} ({@link #POSE_STALE}) it commands a
 * stop; a fresh one is carried forward to now with the last command, to make up for its latency.
 */
public final class FollowPathModule extends RobotModule {
    public static final Duration PERIOD = Duration.ofMillis(50);
    /**
     * A pose older than this (robot time, from its {@code t}: when the odometry it comes from was read) is
     * not driven on. Poses come at 20 Hz while the robot moves and 4 Hz while it stands (the base's
     * odometry rate), and a pose has three broker hops behind it, which at 20x simulated speed on a loaded
     * machine can take a simulated half second. A younger pose is driven on as predicted to now with the
     * last command ({@link #predict}).
     */
    public static final double POSE_STALE = 1.0;
    /** Goals closer than this (m) are the same goal. */
    private static final double SAME_GOAL = 0.001;
    /** A plan whose first point is farther than this (m) from the robot was made from somewhere else. */
    private static final double PLAN_START_TOLERANCE = 0.3;

    private final RobotGeometry geometry;
    private final PathFollower.Tuning tuning;
    private Optional<Map<String, Object>> plan = Optional.empty();
    private RobotPose pose;
    private PathFollower.Command commanded = PathFollower.Command.STOP;
    private double poseAt = Double.NEGATIVE_INFINITY;
    private PathFollower.Sonar sonar = PathFollower.Sonar.NONE;
    private PathFollower follower;
    private boolean exact;
    private Point requested;
    private RobotTime.Cancellable tick;
    /** The goal of a {@code follow_path} waiting for its fresh plan, or null. */
    private Point replanningFor;

    public FollowPathModule(ModuleContext context, RobotGeometry geometry, PathFollower.Tuning tuning) {
        super(context, "follow_path");
        this.geometry = geometry;
        this.tuning = tuning;
    }

    @Override
    protected void onStart() {
        define("velocity_command", Map.of("v", "number", "w", "number"), List.of("v", "w"), false,
                "Body velocity for the base: forward m/s, turn rate rad/s (+ = left).");
        define("autonomous_stopped", Map.of("reached", "boolean", "reason", "string"), List.of("reached"), false,
                "follow_path ended: reached the goal, or not and why (blocked, stop_robot, goal in obstacle, no plan).");
        on("navigator_plan", this::onPlan);
        on("robot_pose", m -> {
            pose = new RobotPose(number(m.data(), "x", 0), number(m.data(), "y", 0), number(m.data(), "theta", 0));
            poseAt = Math.min(now(), number(m.data(), "t", now()));
        });
        on("sonar", this::onSonar);
        on("follow_path", this::onFollowPath);
        on("stop_robot", m -> stop(false, "stop_robot"));
        tick = every(PERIOD, this::control);
    }

    private void onSonar(Message m) {
        if (!(m.data().get("ranges") instanceof List<?> list)) {
            return;
        }
        double[] r = new double[list.size()];
        double[] a = new double[list.size()];
        for (int i = 0; i < r.length; i++) {
            r[i] = list.get(i) instanceof Number n ? n.doubleValue() : Double.NaN;
            a[i] = 2 * Math.PI * i / r.length;
        }
        sonar = new PathFollower.Sonar(r, a, geometry.sonarMountRadius());
    }

    private void onPlan(Message m) {
        plan = Boolean.TRUE.equals(m.data().get("ok")) ? Optional.of(m.data()) : Optional.empty();
        if (replanningFor != null && goalOf(m.data()).filter(g -> g.distanceTo(replanningFor) < SAME_GOAL).isPresent()) {
            replanningFor = null;
            begin();
        }
    }

    /**
     * {@code follow_path{x, y}} names the goal it means. The latest plan serves only when it is for that
     * goal and starts where the robot is; otherwise (a task resumed after a preemption drove the robot
     * elsewhere, or another task planned since) the goal is planned again from here first.
     */
    private void onFollowPath(Message m) {
        Optional<Point> goal = pointOf(m.data());
        if (goal.isPresent() && !planServes(goal.get())) {
            replanningFor = goal.get();
            publish("set_goal", Map.of("x", goal.get().x(), "y", goal.get().y()));
            return;
        }
        begin();
    }

    private boolean planServes(Point goal) {
        if (plan.isEmpty() || goalOf(plan.get()).filter(g -> g.distanceTo(goal) < SAME_GOAL).isEmpty()) {
            return false;
        }
        if (pose == null || !(plan.get().get("path") instanceof List<?> pts) || pts.isEmpty()
                || !(pts.get(0) instanceof List<?> first) || first.size() != 2
                || !(first.get(0) instanceof Number x) || !(first.get(1) instanceof Number y)) {
            return true;
        }
        return Math.hypot(x.doubleValue() - pose.x(), y.doubleValue() - pose.y()) <= PLAN_START_TOLERANCE;
    }

    private static Optional<Point> goalOf(Map<String, Object> planData) {
        return pointOf(planData.get("goal"));
    }

    /** {@code {x, y}} as a point, when it is a map with two numbers there. */
    private static Optional<Point> pointOf(Object value) {
        return value instanceof Map<?, ?> p && p.get("x") instanceof Number x && p.get("y") instanceof Number y
                ? Optional.of(new Point(x.doubleValue(), y.doubleValue())) : Optional.empty();
    }

    private void begin() {
        if (plan.isEmpty()) {
            finish(false, "no plan: set_goal first (or the last plan was not ok)");
            return;
        }
        List<Point> path = new ArrayList<>();
        if (plan.get().get("path") instanceof List<?> pts) {
            for (Object o : pts) {
                if (o instanceof List<?> xy && xy.size() == 2 && xy.get(0) instanceof Number x && xy.get(1) instanceof Number y) {
                    path.add(new Point(x.doubleValue(), y.doubleValue()));
                }
            }
        }
        if (path.isEmpty()) {
            finish(false, "empty plan");
            return;
        }
        exact = !Boolean.FALSE.equals(plan.get().get("exact"));
        requested = path.get(path.size() - 1);
        if (plan.get().get("goal") instanceof Map<?, ?> g && g.get("x") instanceof Number x && g.get("y") instanceof Number y) {
            requested = new Point(x.doubleValue(), y.doubleValue());
        }
        follower = new PathFollower(path, geometry.radius(), tuning);
    }

    private void control() {
        if (follower == null) {
            return;
        }
        double age = now() - poseAt;
        if (pose == null || age > POSE_STALE) {
            command(PathFollower.Command.STOP);
            return;
        }
        RobotPose at = predict(pose, commanded, age);
        PathFollower.Output out = follower.update(at.x(), at.y(), at.theta(), sonar, now());
        switch (out.status()) {
            case FOLLOWING -> command(out.command());
            case REACHED -> {
                if (exact) {
                    stop(true, "reached");
                } else {
                    stop(false, String.format(Locale.ROOT, "goal in obstacle: stopped at the nearest free point, %.2f m from the goal",
                            requested.distanceTo(pose.x(), pose.y())));
                }
            }
            case BLOCKED -> stop(false, String.format(Locale.ROOT, "blocked: obstacle %.2f m ahead for %.0f s",
                    out.frontClearance(), tuning.blockedTimeout()));
        }
    }

    private void command(PathFollower.Command c) {
        commanded = c;
        publish("velocity_command", Map.of("v", fine(c.v()), "w", fine(c.w())));
    }

    /**
     * Where the robot is now if it was at {@code p} {@code age} seconds ago and has since driven the last
     * command: the pose comes through three broker hops (odometry, localisation), and driving on where the
     * robot was makes the loop overshoot and weave, the more the faster the simulation runs.
     */
    static RobotPose predict(RobotPose p, PathFollower.Command c, double age) {
        if (age <= 0 || (c.v() == 0 && c.w() == 0)) {
            return p;
        }
        double mid = p.theta() + c.w() * age / 2;
        return new RobotPose(p.x() + c.v() * age * Math.cos(mid), p.y() + c.v() * age * Math.sin(mid),
                PathFollower.normalize(p.theta() + c.w() * age));
    }

    private void stop(boolean reached, String reason) {
        command(PathFollower.Command.STOP);
        if (replanningFor != null) {
            replanningFor = null;
            finish(reached, reason);
        }
        if (follower != null) {
            follower = null;
            finish(reached, reason);
        }
    }

    private void finish(boolean reached, String reason) {
        publish("autonomous_stopped", Map.of("reached", reached, "reason", reason));
    }

    @Override
    protected void onClose() {
        if (tick != null) {
            tick.cancel();
        }
    }

    @Override
    public String toString() {
        return name() + (follower == null ? " idle" : " following " + Arrays.toString(new Object[] {follower.goal()}));
    }
}
