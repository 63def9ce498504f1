package org.robograph.agent.nav;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionStage;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotModule;
import org.robograph.jipc.client.Message;

/**
 * The navigator ({@code robot/navigator}): answers {@code set_goal{x,y}} with
 * {@code navigator_plan{ok, path, exact, length, goal, reason}}, planned with A* from the latest
 * {@code robot_pose} on the map's occupancy grid inflated by the robot radius. {@code ok} is true when
 * there is a path to drive: to the goal, or ({@code exact} false) to the free point nearest to a goal
 * that lies inside an obstacle, so that GO_POINT goes on and ends {@code not_reached}; it is false when
 * there is no pose (a goal waits up to {@link #POSE_WAIT} for the first one), or no free point near the goal, or no path at all.
 */
public final class NavigatorModule extends RobotModule {
    private final AStarPlanner planner;
    /** How long a goal waits for the first pose after the navigator started. */
    public static final java.time.Duration POSE_WAIT = java.time.Duration.ofSeconds(3);

    private Optional<RobotPose> pose = Optional.empty();
    private final CompletableFuture<Void> located = new CompletableFuture<>();
    private Message waiting;
    private org.robograph.agent.app.RobotTime.Cancellable waitTimer;

    public NavigatorModule(ModuleContext context, AStarPlanner planner) {
        super(context, "navigator");
        this.planner = planner;
    }

    @Override
    protected void onStart() {
        define("navigator_plan", Map.of("ok", "boolean", "path", "list", "exact", "boolean", "length", "number",
                        "goal", "map", "reason", "string"), List.of("ok", "path"), false,
                "Answer to set_goal: ok when there is a path (list of [x, y], m) to the goal or, exact=false, to the free point nearest to it.");
        on("robot_pose", m -> {
            pose = Optional.of(new RobotPose(number(m.data(), "x", 0), number(m.data(), "y", 0), number(m.data(), "theta", 0)));
            located.complete(null);
            if (waiting != null) {
                Message goal = waiting;
                waiting = null;
                waitTimer.cancel();
                onGoal(goal);
            }
        });
        on("set_goal", m -> {
            if (pose.isEmpty()) {
                // just started: answer when the first pose arrives (or say there is none after a while)
                waiting = m;
                if (waitTimer != null) {
                    waitTimer.cancel();
                }
                waitTimer = after(POSE_WAIT, () -> {
                    if (waiting != null) {
                        Message goal = waiting;
                        waiting = null;
                        onGoal(goal);
                    }
                });
                return;
            }
            onGoal(m);
        });
    }

    /** Completes when the navigator has its first {@code robot_pose}: from then on a goal is planned at once. */
    public CompletionStage<Void> located() {
        return located;
    }

    private void onGoal(Message m) {
        Object gx = m.data().get("x");
        Object gy = m.data().get("y");
        Map<String, Object> out = new LinkedHashMap<>();
        if (!(gx instanceof Number) || !(gy instanceof Number)) {
            out.put("ok", false);
            out.put("path", List.of());
            out.put("reason", "set_goal needs numbers x and y, got " + m.data());
            publish("navigator_plan", out);
            return;
        }
        Point goal = new Point(((Number) gx).doubleValue(), ((Number) gy).doubleValue());
        out.put("goal", Map.of("x", goal.x(), "y", goal.y()));
        if (pose.isEmpty()) {
            out.put("ok", false);
            out.put("path", List.of());
            out.put("exact", false);
            out.put("reason", "no robot_pose within " + POSE_WAIT.toSeconds() + " s");
            publish("navigator_plan", out);
            return;
        }
        Plan plan = planner.plan(pose.get().point(), goal);
        List<List<Double>> path = new ArrayList<>();
        for (Point p : plan.path()) {
            path.add(List.of(round(p.x()), round(p.y())));
        }
        out.put("ok", plan.found());
        out.put("path", path);
        out.put("exact", plan.exact());
        out.put("length", round(plan.length()));
        out.put("reason", plan.reason().orElse(""));
        publish("navigator_plan", out);
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }
}
