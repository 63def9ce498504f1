package org.robograph.sim.demo;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.nets.model.PetriNet;
import org.robograph.sim.fleet.SurveillanceNet;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.ScriptedActor;
import org.robograph.sim.world.World;

/**
 * The surveillance scenario on a world with patrol points and a dock: one contiguous route per robot.
 * Each route is split west to east and visited south to north; a robot starts in the corridor (the y of
 * the world's {@code corridor*} point) below its first point. The world's intruders are brought forward
 * so that the first one starts moving {@link #INTRUDER_AT} seconds into the run (the office world has it
 * at minute 2, too late for a short demo). The first robot has a "weak battery": its docking threshold
 * ({@link #WEAK_DOCK_BELOW} %) is above the simulated battery's starting charge (90 %, and the simulator
 * has no seam to start lower), so it is sent to DOCK as soon as its patrol starts, charges to
 * {@link #WEAK_CHARGE_TO} % and resumes; the others dock below {@link #DOCK_BELOW} %. A robot silent for
 * {@code lostAfter} seconds is lost: its route goes to the nearest robot ({@code takeover.LOST.HEIR} is the heir's
 * route followed by the lost one's) and comes back when it is heard again.
 */
public record SurveillanceScenario(World world, List<String> robots, Map<String, Pose> starts,
                                   Map<String, List<NamedPoint>> routes, NamedPoint dock,
                                   Map<String, Double> dockBelow, Map<String, Double> chargeTo, double minChargeSeconds,
                                   double lostAfter)
        implements Scenario {
    public static final double INTRUDER_AT = 10;
    /**
     * Simulated seconds without a robot's {@code battery} (1 Hz) before the fleet gives its route to another.
     * Generous, because at 10x a loaded machine can hold messages back for a wall second or more while the
     * simulated clock (and the fleet's timers) go on.
     */
    public static final double LOST_AFTER = 30;
    public static final double WEAK_DOCK_BELOW = 90.5;
    public static final double WEAK_CHARGE_TO = 91;
    public static final double DOCK_BELOW = 20;
    public static final double CHARGE_TO = 80;

    public static SurveillanceScenario of(World world, int robotCount) {
        return of(world, robotCount, LOST_AFTER);
    }

    /** With {@code lostAfter} simulated seconds of silence before a robot is lost (instead of {@link #LOST_AFTER}). */
    public static SurveillanceScenario of(World world, int robotCount, double lostAfter) {
        List<NamedPoint> patrol = new ArrayList<>(world.points(NamedPoint.Kind.PATROL));
        if (patrol.size() < robotCount) {
            throw new IllegalArgumentException("world '" + world.name() + "' has " + patrol.size()
                    + " patrol points, fewer than " + robotCount + " robots");
        }
        NamedPoint dock = world.points(NamedPoint.Kind.DOCK).stream().findFirst()
                .orElseThrow(() -> new IllegalArgumentException("world '" + world.name() + "' has no dock"));
        Optional<Double> corridorY = world.points().stream().filter(p -> p.name().startsWith("corridor"))
                .map(p -> p.position().y()).findFirst();
        patrol.sort(Comparator.comparingDouble((NamedPoint p) -> p.position().x()).thenComparingDouble(p -> p.position().y()));
        List<String> robots = new ArrayList<>();
        Map<String, Pose> starts = new LinkedHashMap<>();
        Map<String, List<NamedPoint>> routes = new LinkedHashMap<>();
        Map<String, Double> dockBelow = new LinkedHashMap<>();
        Map<String, Double> chargeTo = new LinkedHashMap<>();
        for (int i = 0; i < robotCount; i++) {
            String r = "r" + (i + 1);
            int from = i * patrol.size() / robotCount;
            int to = (i + 1) * patrol.size() / robotCount;
            List<NamedPoint> route = new ArrayList<>(patrol.subList(from, to));
            route.sort(Comparator.comparingDouble((NamedPoint p) -> p.position().y()).thenComparingDouble(p -> p.position().x()));
            NamedPoint first = route.get(0);
            starts.put(r, new Pose(first.position().x(), corridorY.orElse(first.position().y()), 0));
            robots.add(r);
            routes.put(r, List.copyOf(route));
            dockBelow.put(r, i == 0 ? WEAK_DOCK_BELOW : DOCK_BELOW);
            chargeTo.put(r, i == 0 ? WEAK_CHARGE_TO : CHARGE_TO);
        }
        return new SurveillanceScenario(withEarlyIntruders(world), List.copyOf(robots), starts, routes, dock, dockBelow,
                chargeTo, 10, lostAfter);
    }

    @Override
    public Map<String, Object> fleetArgs() {
        Map<String, Object> r = new LinkedHashMap<>();
        routes.forEach((robot, points) -> r.put(robot, points.stream()
                .map(p -> (Object) Map.of("x", p.position().x(), "y", p.position().y())).toList()));
        Map<String, Object> args = new LinkedHashMap<>();
        args.put("routes", r);
        args.put("dock_x", dock.position().x());
        args.put("dock_y", dock.position().y());
        args.put("dock_below", new LinkedHashMap<>(dockBelow));
        args.put("charge_to", new LinkedHashMap<>(chargeTo));
        args.put("min_charge_seconds", minChargeSeconds);
        // takeover.LOST.HEIR: the heir's route followed by the lost robot's (SURVEILLANCE picks the heir)
        Map<String, Object> takeover = new LinkedHashMap<>();
        for (String lost : robots) {
            Map<String, Object> byHeir = new LinkedHashMap<>();
            for (String heir : robots) {
                if (!heir.equals(lost)) {
                    List<Object> both = new ArrayList<>((List<?>) r.get(heir));
                    both.addAll((List<?>) r.get(lost));
                    byHeir.put(heir, both);
                }
            }
            takeover.put(lost, byHeir);
        }
        args.put("takeover", takeover);
        args.put("lost_after", lostAfter);
        return args;
    }

    static World withEarlyIntruders(World w) {
        double first = w.actors().stream().filter(a -> a.kind() == ScriptedActor.Kind.INTRUDER)
                .flatMap(a -> a.path().stream().skip(a.path().size() > 1 ? 1 : 0).limit(1))
                .mapToDouble(ScriptedActor.Waypoint::time).min().orElse(INTRUDER_AT);
        double shift = Math.max(0, first - INTRUDER_AT);
        List<ScriptedActor> actors = new ArrayList<>();
        for (ScriptedActor a : w.actors()) {
            if (a.kind() != ScriptedActor.Kind.INTRUDER || shift == 0) {
                actors.add(a);
                continue;
            }
            List<ScriptedActor.Waypoint> path = new ArrayList<>();
            for (ScriptedActor.Waypoint p : a.path()) {
                path.add(new ScriptedActor.Waypoint(Math.max(0, p.time() - shift), p.position()));
            }
            actors.add(new ScriptedActor(a.name(), a.kind(), a.radius(), a.loop(), dedupe(path)));
        }
        return new World(w.name(), w.width(), w.height(), w.walls(), w.doors(), w.points(), actors);
    }

    private static List<ScriptedActor.Waypoint> dedupe(List<ScriptedActor.Waypoint> path) {
        List<ScriptedActor.Waypoint> out = new ArrayList<>();
        for (ScriptedActor.Waypoint p : path) {
            if (!out.isEmpty() && out.get(out.size() - 1).time() == p.time()) {
                out.set(out.size() - 1, p);
            } else {
                out.add(p);
            }
        }
        return out;
    }

    @Override
    public String name() {
        return "surveillance";
    }

    @Override
    public PetriNet fleetNet() {
        return SurveillanceNet.forRobots(robots, "ground_truth");
    }

    @Override
    public boolean endsWithFleetTask() {
        return false;
    }
}
