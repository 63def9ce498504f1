package org.robograph.sim.demo;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import java.util.function.DoubleSupplier;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.robograph.jipc.client.JipcClient;

/**
 * What the demo shows: a JIPC client ({@code fleet/monitor}) following every dispatcher's
 * {@code Petri_Net_Status}, each robot's {@code ground_truth} (10 Hz, lighter than {@code robot_pose}) and {@code battery}, the {@code intrusion_alarm}s
 * and {@code investigation_done}s. From them it keeps one status line per robot and the run's summary
 * (points visited, alarms with the robot sent and the nearest idle one, queued alarms, response times,
 * preemptions, lost robots with who took their route over and whether they came back); what the fleet net
 * decided it reads from the fired transitions of {@code fleet/dispatch} (SurveillanceNet's names).
 * Times are simulated seconds. Thread-safe: handlers and readers synchronise on this object.
 */
public final class FleetMonitor implements AutoCloseable {
    /** A patrol GO_POINT that ends "reached" farther than this from every point of the robot's route is not counted. */
    public static final double VISIT_RADIUS = 0.6;
    /** A robot whose ground truth moved more than this (m) since the last time counted as moving, moved. */
    public static final double MOVED = 0.05;
    private static final boolean TRACE = Boolean.getBoolean("robograph.demo.trace");
    private final JipcClient client;
    private final Scenario scenario;
    private final DoubleSupplier now;
    private final Map<String, RobotState> robots = new LinkedHashMap<>();
    private final List<Map<String, Object>> alarms = new ArrayList<>();
    private final List<Map<String, Object>> preemptions = new ArrayList<>();
    private final List<String> errors = new ArrayList<>();
    private volatile boolean fleetEnded;
    /** Every loss of a robot, in order; {@code openLosses}: the current one per robot, until it is back. */
    private final List<Map<String, Object>> lost = new ArrayList<>();
    private final Map<String, Map<String, Object>> openLosses = new LinkedHashMap<>();
    private final java.util.Set<String> gone = new java.util.HashSet<>();
    private static final Pattern ALARM_TAKEN = Pattern.compile("(alarm|serve)_(.+)");
    private static final Pattern GONE = Pattern.compile("gone_(?:idle|investigating|docking|returning)_(.+)");
    private static final Pattern ACCEPTED = Pattern.compile("accepted_(.+)");
    private static final Pattern ADOPTED = Pattern.compile("adopt_(.+)_by_(.+)");
    private static final Pattern RESTARTED_ID = Pattern.compile("patrol_(.+)_\\d+");
    private final Map<String, Map<String, Object>> lastLoss = new LinkedHashMap<>();
    private static final Pattern TAKEOVER_ID = Pattern.compile("takeover_(.+)_by_.+");
    private static final Pattern BACK = Pattern.compile("back_(.+?)(?:_from_(.+))?");

    private static final class RobotState {
        double x = Double.NaN;
        double y = Double.NaN;
        double theta;
        Double battery;
        boolean charging;
        final Map<String, String[]> instances = new LinkedHashMap<>(); // id -> {net, marking, state}
        final List<String> visited = new ArrayList<>();
        int falseArrivals;
        Double lastVisitAt;
        Double lastMoveAt;
        double movedFromX = Double.NaN;
        double movedFromY = Double.NaN;
    }

    /** {@code client} null: fed by the caller (tests), closing does nothing. */
    FleetMonitor(JipcClient client, Scenario scenario, DoubleSupplier now) {
        this.client = client;
        this.scenario = scenario;
        this.now = now;
        scenario.robots().forEach(r -> robots.put(r, new RobotState()));
    }

    public static FleetMonitor start(String host, int port, Optional<String> token, Scenario scenario,
                                     DoubleSupplier now) throws Exception {
        JipcClient c = JipcClient.builder().address(host, port).name("fleet/monitor").token(token.orElse(null)).build();
        try {
            c.connect().get(15, TimeUnit.SECONDS);
            FleetMonitor m = new FleetMonitor(c, scenario, now);
            c.subscribe("Petri_Net_Status", "*", msg -> m.status(msg.data()));
            c.subscribe("ground_truth", "*/sim", msg -> m.pose(root(msg.from()), msg.data()));
            c.subscribe("battery", "*", msg -> m.battery(root(msg.from()), msg.data()));
            c.subscribe("intrusion_alarm", "*", msg -> m.alarm(msg.data()));
            c.subscribe("investigation_done", "*", msg -> m.investigated(root(msg.from()), msg.data()));
            c.catalog().get(15, TimeUnit.SECONDS);
            return m;
        } catch (Exception | Error e) {
            c.close();
            throw e;
        }
    }

    private static String root(String name) {
        int s = name.indexOf('/');
        return s < 0 ? name : name.substring(0, s);
    }

    synchronized void pose(String robot, Map<String, Object> d) {
        RobotState s = robots.get(robot);
        if (s != null) {
            s.x = num(d.get("x"));
            s.y = num(d.get("y"));
            s.theta = d.get("theta") instanceof Number t ? t.doubleValue() : 0;
            if (Double.isNaN(s.movedFromX) || Math.hypot(s.x - s.movedFromX, s.y - s.movedFromY) > MOVED) {
                if (!Double.isNaN(s.movedFromX)) {
                    s.lastMoveAt = round(now.getAsDouble());
                }
                s.movedFromX = s.x;
                s.movedFromY = s.y;
            }
        }
    }

    private synchronized void battery(String robot, Map<String, Object> d) {
        RobotState s = robots.get(robot);
        if (s != null) {
            s.battery = num(d.get("percent"));
            s.charging = Boolean.TRUE.equals(d.get("charging"));
        }
    }

    synchronized void status(Map<String, Object> d) {
        String robot = root(String.valueOf(d.get("dispatcher")));
        if (TRACE) {
            System.err.printf(Locale.ROOT, "trace t=%.2f %s %s %s %s %s %s%n", now.getAsDouble(), d.get("dispatcher"), d.get("kind"),
                    d.get("id"), d.get("transition"), d.get("marking"), d.get("vars"));
        }
        RobotState s = robots.get(robot);
        String kind = String.valueOf(d.get("kind"));
        String id = String.valueOf(d.get("id"));
        String net = String.valueOf(d.get("net"));
        if ("ended".equals(kind) && "error".equals(d.get("status"))) {
            errors.add(d.get("dispatcher") + ": " + id + " (" + net + ") ended with error: " + d.get("error"));
        }
        if (s == null) {
            if ("fleet/dispatch".equals(d.get("dispatcher"))) {
                if ("ended".equals(kind)) {
                    fleetEnded = true;
                }
                if ("fired".equals(kind)) {
                    fleetFired(String.valueOf(d.get("transition")));
                }
            }
            return;
        }
        String marking = d.get("marking") instanceof List<?> l ? String.join(",", l.stream().map(String::valueOf).toList()) : null;
        String[] inst = s.instances.computeIfAbsent(id, k -> new String[] {net, "", "running"});
        if (marking != null) {
            inst[1] = marking;
        }
        double t = now.getAsDouble();
        switch (kind) {
            case "started", "resumed" -> inst[2] = "running";
            case "suspended" -> inst[2] = "suspended";
            case "queued" -> inst[2] = "queued";
            case "ended", "dequeued" -> {
                s.instances.remove(id);
                if ("PATROL".equals(net)) {
                    for (Map<String, Object> p : preemptions) {
                        if (p.get("robot").equals(robot) && p.get("task").equals(id) && p.get("resumedAt") == null) {
                            p.put("endedSuspendedAt", round(t));
                        }
                    }
                }
            }
            default -> { }
        }
        if ("ended".equals(kind) && ("PATROL_GO".equals(id) && "reached".equals(d.get("result"))
                || "TOUR_SHOW".equals(id) && "ok".equals(d.get("result")))) {
            Optional<String> p = scenario.routePointNear(robot, s.x, s.y, VISIT_RADIUS);
            if (p.isPresent()) {
                s.visited.add(p.get());
                s.lastVisitAt = round(t);
            } else {
                s.falseArrivals++;
            }
        }
        if ("suspended".equals(kind) && "PATROL".equals(net)) {
            Map<String, Object> p = new LinkedHashMap<>();
            p.put("robot", robot);
            p.put("task", id);
            p.put("suspendedAt", round(t));
            p.put("by", null);
            p.put("resumedAt", null);
            preemptions.add(p);
        }
        Matcher restarted = RESTARTED_ID.matcher(id);
        if ("started".equals(kind) && restarted.matches() && restarted.group(1).equals(robot) && lastLoss.containsKey(robot)) {
            lastLoss.get(robot).putIfAbsent("ownPatrolRestartedAt", round(t));
        }
        Matcher takeover = TAKEOVER_ID.matcher(id);
        if ("started".equals(kind) && takeover.matches()) {
            Map<String, Object> l = openLosses.get(takeover.group(1));
            if (l != null && robot.equals(l.get("takenOverBy"))) {
                l.put("takeoverStartedAt", round(t));
            }
        }
        if ("started".equals(kind) && (id.startsWith("dock_") || id.startsWith("investigate_") || id.startsWith("takeover_"))) {
            for (Map<String, Object> p : preemptions) {
                if (p.get("robot").equals(robot) && p.get("by") == null) {
                    p.put("by", net);
                }
            }
            if (id.startsWith("investigate_")) {
                for (Map<String, Object> a : alarms) {
                    if (robot.equals(a.get("assigned")) && a.get("startedAt") == null) {
                        a.put("startedAt", round(t));
                        break;
                    }
                }
            }
        }
        if ("resumed".equals(kind) && "PATROL".equals(net)) {
            for (Map<String, Object> p : preemptions) {
                if (p.get("robot").equals(robot) && p.get("task").equals(id) && p.get("resumedAt") == null) {
                    p.put("resumedAt", round(t));
                }
            }
        }
        if ("ended".equals(kind) && "INV_GO".equals(id)) {
            for (Map<String, Object> a : alarms) {
                if (robot.equals(a.get("assigned")) && a.get("arrivedAt") == null) {
                    a.put("arrivedAt", round(t));
                    a.put("arrival", d.get("result"));
                }
            }
        }
    }

    /** What a fired transition of SURVEILLANCE (its generated names) says about alarms and lost robots. */
    private void fleetFired(String transition) {
        double t = now.getAsDouble();
        Matcher taken = ALARM_TAKEN.matcher(transition);
        Matcher goneM = GONE.matcher(transition);
        Matcher adopted = ADOPTED.matcher(transition);
        Matcher back = BACK.matcher(transition);
        Matcher accepted = ACCEPTED.matcher(transition);
        if (taken.matches()) {
            boolean fromQueue = taken.group(1).equals("serve");
            firstAlarm(a -> a.get("assigned") == null && !Boolean.TRUE.equals(a.get("dropped"))
                    && fromQueue == Boolean.TRUE.equals(a.get("queued"))).ifPresent(a -> {
                        a.put("assigned", taken.group(2));
                        a.put("assignedAt", round(t));
                        if (fromQueue) {
                            a.put("queuedSeconds", round(t - (Double) a.get("at")));
                        }
                    });
        } else if (transition.equals("queue_alarm") || transition.equals("drop_alarm")) {
            firstAlarm(a -> a.get("assigned") == null && !Boolean.TRUE.equals(a.get("queued"))
                    && !Boolean.TRUE.equals(a.get("dropped")))
                    .ifPresent(a -> a.put(transition.equals("queue_alarm") ? "queued" : "dropped", true));
        } else if (goneM.matches()) {
            String r = goneM.group(1);
            gone.add(r);
            // its dispatcher is presumed gone with it: what it was running is not shown any more
            RobotState state = robots.get(r);
            if (state != null) {
                state.instances.clear();
            }
            Map<String, Object> l = openLoss(r);
            l.put("noticedAt", round(t));
            l.put("nearestRemaining", nearestTo(r));
            if (transition.startsWith("gone_investigating_")) {
                // SURVEILLANCE queues the alarm again for another robot
                firstAlarm(a -> r.equals(a.get("assigned")) && a.get("doneAt") == null).ifPresent(a -> {
                    a.put("abandonedBy", r);
                    a.put("assigned", null);
                    a.put("queued", true);
                });
            }
        } else if (adopted.matches()) {
            Map<String, Object> l = openLoss(adopted.group(1));
            l.put("takenOverBy", adopted.group(2));
            l.put("takenOverAt", round(t));
        } else if (accepted.matches()) {
            Map<String, Object> l = lastLoss.get(accepted.group(1));
            if (l != null) {
                l.put("reinstatedAt", round(t));
            }
        } else if (back.matches()) {
            gone.remove(back.group(1));
            Map<String, Object> l = openLoss(back.group(1));
            l.put("backAt", round(t));
            l.put("routeGivenBackBy", back.group(2));
            openLosses.remove(back.group(1));
        }
    }

    private Optional<Map<String, Object>> firstAlarm(java.util.function.Predicate<Map<String, Object>> which) {
        return alarms.stream().filter(which).findFirst();
    }

    private Map<String, Object> openLoss(String robot) {
        return openLosses.computeIfAbsent(robot, k -> {
            Map<String, Object> l = lostEntry(k);
            lost.add(l);
            lastLoss.put(k, l);
            return l;
        });
    }

    /** The robot, not lost, whose latest pose is nearest to {@code robot}'s (null when none has a pose). */
    private String nearestTo(String robot) {
        RobotState lostOne = robots.get(robot);
        String nearest = null;
        double best = Double.MAX_VALUE;
        for (Map.Entry<String, RobotState> e : robots.entrySet()) {
            RobotState s = e.getValue();
            if (e.getKey().equals(robot) || gone.contains(e.getKey()) || Double.isNaN(s.x) || lostOne == null
                    || Double.isNaN(lostOne.x)) {
                continue;
            }
            double dist = Math.hypot(s.x - lostOne.x, s.y - lostOne.y);
            if (dist < best) {
                best = dist;
                nearest = e.getKey();
            }
        }
        return nearest;
    }

    synchronized void alarm(Map<String, Object> d) {
        double x = num(d.get("x"));
        double y = num(d.get("y"));
        Map<String, Object> a = new LinkedHashMap<>();
        a.put("x", x);
        a.put("y", y);
        a.put("seenBy", d.get("robot"));
        a.put("at", round(now.getAsDouble()));
        Map<String, Object> distances = new LinkedHashMap<>();
        String nearest = null;
        double best = Double.MAX_VALUE;
        for (Map.Entry<String, RobotState> e : robots.entrySet()) {
            RobotState s = e.getValue();
            if (Double.isNaN(s.x)) {
                continue;
            }
            double dist = Math.hypot(s.x - x, s.y - y);
            boolean idle = !gone.contains(e.getKey())
                    && s.instances.values().stream().noneMatch(i -> "DOCK".equals(i[0]) || "INVESTIGATE".equals(i[0]));
            distances.put(e.getKey(), Map.of("distance", round(dist), "idle", idle));
            if (idle && dist < best) {
                best = dist;
                nearest = e.getKey();
            }
        }
        a.put("robots", distances);
        a.put("nearestIdle", nearest);
        a.put("assigned", null);
        a.put("queued", false);
        alarms.add(a);
    }

    synchronized void investigated(String robot, Map<String, Object> d) {
        for (Map<String, Object> a : alarms) {
            if (robot.equals(a.get("assigned")) && a.get("doneAt") == null) {
                double t = now.getAsDouble();
                a.put("doneAt", round(t));
                a.put("responseSeconds", round(t - (Double) a.get("at")));
                a.put("result", d.get("result"));
                return;
            }
        }
    }

    /** The demo killed {@code robot}'s agent at simulated time {@code t}. */
    public synchronized void killed(String robot, double t) {
        openLoss(robot).put("killedAt", round(t));
    }

    /** The demo started {@code robot}'s agent again at simulated time {@code t}. */
    public synchronized void revived(String robot, double t) {
        openLoss(robot).put("revivedAt", round(t));
    }

    /** The latest ground-truth pose of {@code robot}: x, y, heading (radians); empty before the first. */
    public synchronized Optional<double[]> pose(String robot) {
        RobotState s = robots.get(robot);
        return s == null || Double.isNaN(s.x) ? Optional.empty() : Optional.of(new double[] {s.x, s.y, s.theta});
    }

    private static Map<String, Object> lostEntry(String robot) {
        Map<String, Object> l = new LinkedHashMap<>();
        l.put("robot", robot);
        l.put("killedAt", null);
        l.put("noticedAt", null);
        l.put("nearestRemaining", null);
        l.put("takenOverBy", null);
        l.put("takenOverAt", null);
        l.put("takeoverStartedAt", null);
        l.put("revivedAt", null);
        l.put("backAt", null);
        l.put("routeGivenBackBy", null);
        l.put("reinstatedAt", null);
        return l;
    }

    /** Whether a task of {@code fleet/dispatch} has ended. */
    public boolean fleetTaskEnded() {
        return fleetEnded;
    }

    /** One line per robot: task (running instances, outermost first, with their marking), place, position, battery. */
    public synchronized List<String> statusLines() {
        List<String> lines = new ArrayList<>();
        for (Map.Entry<String, RobotState> e : robots.entrySet()) {
            RobotState s = e.getValue();
            List<String> running = new ArrayList<>();
            List<String> suspended = new ArrayList<>();
            for (String[] i : s.instances.values()) {
                (i[2].equals("running") ? running : suspended).add(i[0] + "[" + i[1] + "]");
            }
            String task = gone.contains(e.getKey()) ? "LOST (no heartbeat)" : running.isEmpty() ? "idle" : String.join(" > ", running);
            if (!suspended.isEmpty()) {
                task += "  (suspended: " + String.join(", ", suspended) + ")";
            }
            String place = Double.isNaN(s.x) ? "?" : scenario.nearestPoint(s.x, s.y);
            lines.add(String.format(Locale.ROOT, "%-3s %-48s near %-14s (%5.1f, %5.1f)  battery %s%s", e.getKey(), task,
                    place, s.x, s.y, s.battery == null ? "?" : String.format(Locale.ROOT, "%.0f%%", s.battery),
                    s.charging ? " charging" : ""));
        }
        return lines;
    }

    /** The summary so far, as a JSON-ready map. */
    public synchronized Map<String, Object> summary() {
        Map<String, Object> out = new LinkedHashMap<>();
        List<Map<String, Object>> rs = new ArrayList<>();
        for (Map.Entry<String, RobotState> e : robots.entrySet()) {
            RobotState s = e.getValue();
            Map<String, Object> r = new LinkedHashMap<>();
            r.put("robot", e.getKey());
            r.put("route", scenario.routes().get(e.getKey()).stream().map(p -> p.name()).toList());
            r.put("pointsVisited", s.visited.size());
            r.put("visited", List.copyOf(s.visited));
            r.put("lastVisitAt", s.lastVisitAt);
            r.put("lastMoveAt", s.lastMoveAt);
            r.put("reachedAwayFromRoute", s.falseArrivals);
            r.put("x", Double.isNaN(s.x) ? null : round(s.x));
            r.put("y", Double.isNaN(s.y) ? null : round(s.y));
            r.put("battery", s.battery);
            rs.add(r);
        }
        out.put("robots", rs);
        out.put("alarms", alarms.stream().map(LinkedHashMap::new).toList());
        out.put("preemptions", preemptions.stream().map(LinkedHashMap::new).toList());
        out.put("lost", lost.stream().map(LinkedHashMap::new).toList());
        out.put("errors", List.copyOf(errors));
        return out;
    }

    private static double num(Object o) {
        return ((Number) o).doubleValue();
    }

    private static double round(double v) {
        return Double.isNaN(v) ? v : Math.round(v * 100) / 100.0;
    }

    @Override
    public void close() {
        if (client != null) {
            client.close();
        }
    }
}
