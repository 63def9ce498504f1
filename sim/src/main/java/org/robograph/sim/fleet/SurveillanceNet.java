package org.robograph.sim.fleet;

import java.util.List;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/**
 * The fleet-level SURVEILLANCE net for a list of robots, generated because its places are per robot.
 *
 * <p><b>Patrols.</b> At start each robot {@code rN} is sent a serial PATROL (priority 0) over its route
 * ({@code params.routes.rN}); {@code vars.patrol_rN} is the id of the patrol it runs now.
 *
 * <p><b>Alarms.</b> An {@code intrusion_alarm{x,y}} sends the <em>nearest idle</em> robot a serial INVESTIGATE
 * of priority 5 (which suspends its patrol); its {@code investigation_done} makes it idle again (the patrol
 * resumes by itself, the dispatcher's suspend/resume). Per robot the places {@code idle_rN},
 * {@code investigating_rN} and {@code docking_rN} show who is busy. One alarm goes to one robot: every
 * transition taking an alarm takes the mark of {@code ready} and the immediate {@code rearm} puts it back in the
 * same step. An alarm while no robot is idle is <em>queued</em> ({@code queue_alarm}): a FIFO of
 * {@link #QUEUE} slots ({@code vars.qx_K}, {@code vars.qy_K}, {@code vars.head} to {@code vars.tail}, the first
 * one's position in {@code vars.hx}, {@code vars.hy}); the immediate {@code serve_rN} sends the first queued
 * alarm to the nearest robot as soon as one is idle. Only a full queue drops an alarm ({@code drop_alarm},
 * counted in {@code vars.dropped}). "Nearest" compares {@code distance(...)} of each idle robot's latest pose
 * ({@code last(poseType, 'rN/*')}); a robot without a pose is never sent; ties go to the robot listed first.
 *
 * <p><b>Battery.</b> A {@code battery} below {@code params.dock_below.rN} while idle sends a serial DOCK of
 * priority 10; its {@code End_Petri_Net} makes the robot idle again.
 *
 * <p><b>Liveness.</b> A robot's first {@code battery} (1 Hz) moves it from {@code waiting_rN} to {@code up_rN}
 * ({@code vars.alive_rN}) and starts its timer {@code hb_rN}; every later one restarts it. Silent for
 * {@code params.lost_after} seconds, the robot is lost ({@code gone_*_rN}: {@code up_rN} to {@code lost_rN},
 * its activity place emptied, an alarm it was investigating queued again, its last pose kept in
 * {@code vars.lx_rN}, {@code vars.ly_rN}) and its route becomes an orphan ({@code orphan_rN}). An orphan route
 * L is adopted ({@code adopt_L_by_H}) by the <em>nearest</em> robot H to L's last pose among the robots that
 * are up and carry no other robot's route ({@code vars.carries_H == ''}): H's patrol is cancelled and it gets
 * a PATROL over {@code params.takeover.L.H} (H's route followed by L's, when given) or else L's route, and the
 * route is marked {@code carried_L}. A robot lost while carrying a route gives it up ({@code release_L_by_H}:
 * an orphan again). A lost robot that is heard again is reinstated ({@code back_L}, {@code back_L_from_H}):
 * its own patrol restarted (its old one cancelled, in case it never stopped) and the robot that carried its
 * route gets its own route back; the robot is {@code returning_L} until its dispatcher answers
 * {@code Petri_Net_Accepted} (a fresh agent's dispatcher may not be connected at its first heartbeat: the
 * patrol is sent again every {@link #RERUN_SECONDS} s), then up and idle again.
 */
public final class SurveillanceNet {
    public static final String NAME = "SURVEILLANCE";
    public static final int INVESTIGATE_PRIORITY = 5;
    public static final int DOCK_PRIORITY = 10;
    /** Alarms kept while no robot is idle; one more is dropped (and counted). */
    public static final int QUEUE = 8;
    /** The pose type the library copy uses. */
    public static final String ROBOT_POSE = "robot_pose";
    /** Seconds between sends of a returning robot's patrol until its dispatcher accepts one. */
    public static final int RERUN_SECONDS = 5;
    /** The distance of a robot without a pose, when choosing who adopts a route. */
    private static final String FAR = "1000000";

    private SurveillanceNet() {
    }

    public static PetriNet forRobots(List<String> robots) {
        return forRobots(robots, ROBOT_POSE);
    }

    /**
     * The net comparing distances on the latest {@code poseType} of each robot ({@code robot_pose}, or in a
     * simulation the 10 Hz {@code ground_truth}: {@code robot_pose} comes at the odometry rate, 50 Hz per robot,
     * which at 10x simulated speed is more than the fleet dispatcher should be made to step through).
     */
    public static PetriNet forRobots(List<String> robots, String poseType) {
        return NetReader.read(xml(robots, poseType), "generated " + NAME + " for " + robots);
    }

    /** The net's XML for r1, r2, r3 is what {@code nets/library/surveillance.net.xml} should hold. */
    public static String xml(List<String> robots) {
        return xml(robots, ROBOT_POSE);
    }

    public static String xml(List<String> robots, String poseType) {
        if (robots.isEmpty()) {
            throw new IllegalArgumentException("no robots");
        }
        return new Generator(robots, poseType).net();
    }

    /** Robot i is idle, has a pose, and no other idle robot with a pose is nearer to (x, y) (ties: the earlier robot). */
    static String nearestGuard(List<String> robots, int i, String poseType) {
        return nearestIdle(robots, i, poseType, "msg.x", "msg.y");
    }

    private static String nearestIdle(List<String> robots, int i, String poseType, String x, String y) {
        StringBuilder g = new StringBuilder(idle(robots.get(i), poseType));
        for (int j = 0; j < robots.size(); j++) {
            if (j != i) {
                g.append(" && (!(").append(idle(robots.get(j), poseType)).append(") || ")
                        .append(distance(robots.get(i), poseType, x, y)).append(j < i ? " < " : " <= ")
                        .append(distance(robots.get(j), poseType, x, y)).append(")");
            }
        }
        return g.toString();
    }

    private static String idle(String r, String poseType) {
        return "vars.state_" + r + " == 'idle' && " + pose(r, poseType) + " != null";
    }

    private static String pose(String r, String poseType) {
        return "last('" + poseType + "', '" + r + "/*')";
    }

    private static String distance(String r, String poseType, String x, String y) {
        String pose = pose(r, poseType);
        return "distance(" + pose + ".x, " + pose + ".y, " + x + ", " + y + ")";
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    /** Writes the XML; one method per part of the net. */
    private static final class Generator {
        private final List<String> robots;
        private final String poseType;
        private final StringBuilder b = new StringBuilder();

        Generator(List<String> robots, String poseType) {
            this.robots = robots;
            this.poseType = poseType;
        }

        String net() {
            b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
            b.append("<net xmlns=\"urn:robograph:net:1\" name=\"").append(NAME).append("\">\n");
            b.append("  <description>Fleet level (scope *): every robot patrols its route; an intrusion_alarm{x,y} sends the nearest idle robot to INVESTIGATE (its patrol is suspended and resumes after), or waits in a queue until a robot is idle; a low battery sends an idle robot to DOCK; the route of a robot silent for lost_after seconds goes to the nearest robot, and comes back when the robot does. Robots: ")
                    .append(String.join(", ", robots)).append(".</description>\n");
            parameters();
            variables();
            b.append("  <places>\n");
            places();
            b.append("  </places>\n");
            b.append("  <transitions>\n");
            b.append("    <transition id=\"begin\" name=\"Begin\" x=\"60\" y=\"100\"/>\n");
            b.append("    <transition id=\"rearm\" name=\"Re-arm\" x=\"20\" y=\"230\"/>\n");
            queueTransitions();
            for (int i = 0; i < robots.size(); i++) {
                robotTransitions(i);
            }
            b.append("  </transitions>\n");
            b.append("  <arcs>\n");
            arcs();
            b.append("  </arcs>\n");
            b.append("</net>\n");
            return b.toString();
        }

        private void parameters() {
            b.append("  <parameters>\n");
            b.append("    <param name=\"routes\" type=\"map\"/>\n");
            b.append("    <param name=\"dock_x\" type=\"number\"/>\n");
            b.append("    <param name=\"dock_y\" type=\"number\"/>\n");
            b.append("    <param name=\"dock_below\" type=\"map\"/>\n");
            b.append("    <param name=\"charge_to\" type=\"map\"/>\n");
            b.append("    <param name=\"min_charge_seconds\" type=\"number\" default=\"0\"/>\n");
            b.append("    <param name=\"takeover\" type=\"map\" default=\"{:}\"/>\n");
            b.append("    <param name=\"lost_after\" type=\"number\" default=\"10\"/>\n");
            b.append("  </parameters>\n");
        }

        private void variables() {
            b.append("  <variables>\n");
            var("n", "integer", "0");
            var("head", "integer", "0");
            var("tail", "integer", "0");
            var("dropped", "integer", "0");
            var("hx", "number", "0");
            var("hy", "number", "0");
            for (int k = 0; k < QUEUE; k++) {
                var("qx_" + k, "number", "0");
                var("qy_" + k, "number", "0");
            }
            for (String r : robots) {
                var("state_" + r, "string", "'idle'");
                var("alive_" + r, "boolean", "false");
                var("carries_" + r, "string", "''");
                var("patrol_" + r, "string", "'patrol_" + r + "'");
                var("ax_" + r, "number", "0");
                var("ay_" + r, "number", "0");
                var("lx_" + r, "number", "0");
                var("ly_" + r, "number", "0");
            }
            b.append("  </variables>\n");
        }

        private void var(String name, String type, String initial) {
            b.append("    <var name=\"").append(name).append("\" type=\"").append(type).append("\" initial=\"").append(initial)
                    .append("\"/>\n");
        }

        private void places() {
            b.append("    <place id=\"start\" name=\"Start patrols\" marked=\"true\" x=\"60\" y=\"40\">\n");
            for (String r : robots) {
                runPatrol("'" + r + "/dispatch'", "vars.patrol_" + r, "params.routes." + r);
            }
            b.append("    </place>\n");
            b.append("    <place id=\"ready\" name=\"Ready for alarms\" x=\"60\" y=\"160\"/>\n");
            b.append("    <place id=\"assigned\" name=\"Alarm taken\" x=\"60\" y=\"300\"/>\n");
            for (int i = 0; i < robots.size(); i++) {
                String r = robots.get(i);
                int x = 160 + 300 * i;
                place("idle_" + r, r + " idle", x, 160);
                place("investigating_" + r, r + " investigating", x - 60, 300);
                place("docking_" + r, r + " docking", x + 60, 300);
                place("waiting_" + r, r + " not heard yet", x - 60, 440);
                place("up_" + r, r + " up", x, 440);
                place("lost_" + r, r + " lost", x, 580);
                place("orphan_" + r, "route of " + r + " unpatrolled", x - 60, 700);
                place("carried_" + r, "route of " + r + " carried by another", x + 60, 700);
                place("returning_" + r, r + " heard again, patrol not yet accepted", x + 60, 580);
            }
        }

        private void place(String id, String name, int x, int y) {
            b.append("    <place id=\"").append(id).append("\" name=\"").append(name).append("\" x=\"").append(x)
                    .append("\" y=\"").append(y).append("\"/>\n");
        }

        private void runPatrol(String to, String id, String points) {
            b.append("      <run net=\"PATROL\" id=\"").append(id).append("\" to=\"").append(to)
                    .append("\" mode=\"serial\" priority=\"0\">\n");
            b.append("        <arg name=\"points\">").append(escape(points)).append("</arg>\n");
            b.append("      </run>\n");
        }

        private void runInvestigate(String r, String x, String y) {
            b.append("      <run net=\"INVESTIGATE\" id=\"'investigate_").append(r).append("_' + vars.n\" to=\"'").append(r)
                    .append("/dispatch'\" mode=\"serial\" priority=\"").append(INVESTIGATE_PRIORITY).append("\">\n");
            b.append("        <arg name=\"x\">").append(x).append("</arg>\n");
            b.append("        <arg name=\"y\">").append(y).append("</arg>\n");
            b.append("      </run>\n");
        }

        private void cancelPatrol(String r, String reason) {
            // <cancel> goes to this dispatcher only: the request is published to the robot's dispatcher by hand
            b.append("      <publish type=\"Cancel_Petri_Net\" to=\"'").append(r).append("/dispatch'\">")
                    .append("<field name=\"id\">vars.patrol_").append(r).append("</field>")
                    .append("<field name=\"reason\">'").append(reason).append("'</field></publish>\n");
        }

        private void open(String id, String name, int x, int y, String priority) {
            b.append("    <transition id=\"").append(id).append("\" name=\"").append(name).append("\" x=\"").append(x)
                    .append("\" y=\"").append(y).append("\"").append(priority == null ? "" : " priority=\"" + priority + "\"")
                    .append(">\n");
        }

        private void on(String type, String from) {
            b.append("      <on type=\"").append(type).append("\"").append(from == null ? "" : " from=\"" + from + "\"")
                    .append("/>\n");
        }

        private void guard(String g) {
            b.append("      <guard>").append(escape(g)).append("</guard>\n");
        }

        private void set(String var, String expr) {
            b.append("      <set var=\"").append(var).append("\">").append(escape(expr)).append("</set>\n");
        }

        private void log(String expr) {
            b.append("      <log>").append(escape(expr)).append("</log>\n");
        }

        private void close() {
            b.append("    </transition>\n");
        }

        /** No robot is idle with a pose. */
        private String noneIdle() {
            StringBuilder g = new StringBuilder();
            for (String r : robots) {
                g.append(g.isEmpty() ? "" : " && ").append("!(").append(idle(r, poseType)).append(")");
            }
            return g.toString();
        }

        /** Appends (x, y) at the tail of the alarm queue (the caller checks that there is room). */
        private void push(String x, String y) {
            for (int k = 0; k < QUEUE; k++) {
                set("qx_" + k, "vars.tail % " + QUEUE + " == " + k + " ? " + x + " : vars.qx_" + k);
                set("qy_" + k, "vars.tail % " + QUEUE + " == " + k + " ? " + y + " : vars.qy_" + k);
            }
            set("hx", "vars.head == vars.tail ? " + x + " : vars.hx");
            set("hy", "vars.head == vars.tail ? " + y + " : vars.hy");
            set("tail", "vars.tail + 1");
        }

        /** The queue slot {@code vars.head} points at, as one expression. */
        private String headSlot(String axis) {
            StringBuilder e = new StringBuilder();
            for (int k = 0; k < QUEUE - 1; k++) {
                e.append("vars.head % ").append(QUEUE).append(" == ").append(k).append(" ? vars.q").append(axis).append("_")
                        .append(k).append(" : ");
            }
            return e.append("vars.q").append(axis).append("_").append(QUEUE - 1).toString();
        }

        private void queueTransitions() {
            open("queue_alarm", "Queue alarm: no robot idle", 20, 360, null);
            on("intrusion_alarm", null);
            guard(noneIdle() + " && vars.tail - vars.head < " + QUEUE);
            log("'SURVEILLANCE: alarm at ' + msg.x + ', ' + msg.y + ' queued: no robot is idle'");
            push("msg.x", "msg.y");
            close();
            open("drop_alarm", "Drop alarm: queue full", 20, 420, null);
            on("intrusion_alarm", null);
            guard(noneIdle() + " && vars.tail - vars.head >= " + QUEUE);
            set("dropped", "vars.dropped + 1");
            log("'SURVEILLANCE: alarm at ' + msg.x + ', ' + msg.y + ' dropped: no robot is idle and " + QUEUE
                    + " alarms are waiting'");
            close();
        }

        private void robotTransitions(int i) {
            String r = robots.get(i);
            int x = 160 + 300 * i;
            open("alarm_" + r, "Alarm: " + r + " nearest", x - 60, 230, null);
            on("intrusion_alarm", null);
            guard(nearestGuard(robots, i, poseType));
            set("n", "vars.n + 1");
            set("state_" + r, "'investigating'");
            set("ax_" + r, "msg.x");
            set("ay_" + r, "msg.y");
            log("'SURVEILLANCE: alarm at ' + msg.x + ', ' + msg.y + ' -> " + r + "'");
            runInvestigate(r, "msg.x", "msg.y");
            close();

            open("serve_" + r, "Queued alarm: " + r + " nearest", x - 100, 230, null);
            guard("vars.head < vars.tail && " + nearestIdle(robots, i, poseType, "vars.hx", "vars.hy"));
            set("n", "vars.n + 1");
            set("state_" + r, "'investigating'");
            set("ax_" + r, "vars.hx");
            set("ay_" + r, "vars.hy");
            log("'SURVEILLANCE: queued alarm at ' + vars.hx + ', ' + vars.hy + ' -> " + r + "'");
            runInvestigate(r, "vars.hx", "vars.hy");
            set("head", "vars.head + 1");
            set("hx", headSlot("x"));
            set("hy", headSlot("y"));
            close();

            open("done_" + r, r + " done", x - 30, 370, null);
            on("investigation_done", r + "/*");
            set("state_" + r, "'idle'");
            close();

            open("low_" + r, r + " battery low", x + 60, 230, null);
            on("battery", r + "/*");
            guard("!msg.charging && msg.percent < params.dock_below." + r);
            set("n", "vars.n + 1");
            set("state_" + r, "'docking'");
            b.append("      <run net=\"DOCK\" id=\"'dock_").append(r).append("_' + vars.n\" to=\"'").append(r)
                    .append("/dispatch'\" mode=\"serial\" priority=\"").append(DOCK_PRIORITY).append("\">\n");
            b.append("        <arg name=\"x\">params.dock_x</arg>\n");
            b.append("        <arg name=\"y\">params.dock_y</arg>\n");
            b.append("        <arg name=\"charge_to\">params.charge_to.").append(r).append("</arg>\n");
            b.append("        <arg name=\"min_seconds\">params.min_charge_seconds</arg>\n");
            b.append("      </run>\n");
            close();

            open("docked_" + r, r + " docked", x + 90, 370, null);
            on("End_Petri_Net", r + "/dispatch");
            guard("msg.net == 'DOCK'");
            set("state_" + r, "'idle'");
            close();

            open("heard_" + r, r + " heard", x - 30, 470, null);
            on("battery", r + "/*");
            set("alive_" + r, "true");
            startHeartbeat(r);
            close();

            open("alive_" + r, r + " alive", x + 60, 500, null);
            on("battery", r + "/*");
            startHeartbeat(r);
            close();

            for (String activity : new String[] {"idle", "investigating", "docking"}) {
                open("gone_" + activity + "_" + r, r + " gone (" + activity + ")", x - 60, 520, null);
                b.append("      <on timer=\"hb_").append(r).append("\"/>\n");
                set("state_" + r, "'lost'");
                set("alive_" + r, "false");
                String pose = pose(r, poseType);
                set("lx_" + r, pose + " != null ? " + pose + ".x : params.routes." + r + "[0].x");
                set("ly_" + r, pose + " != null ? " + pose + ".y : params.routes." + r + "[0].y");
                log("'SURVEILLANCE: " + r + " silent for ' + params.lost_after + ' s: lost while " + activity
                        + (activity.equals("investigating") ? "; its alarm is queued again" : "") + "'");
                if (activity.equals("investigating")) {
                    b.append("      <set var=\"dropped\">vars.tail - vars.head &gt;= ").append(QUEUE)
                            .append(" ? vars.dropped + 1 : vars.dropped</set>\n");
                    // a full queue keeps its alarms; the lost robot's is the one dropped (counted above)
                    for (int k = 0; k < QUEUE; k++) {
                        set("qx_" + k, "vars.tail - vars.head < " + QUEUE + " && vars.tail % " + QUEUE + " == " + k
                                + " ? vars.ax_" + r + " : vars.qx_" + k);
                        set("qy_" + k, "vars.tail - vars.head < " + QUEUE + " && vars.tail % " + QUEUE + " == " + k
                                + " ? vars.ay_" + r + " : vars.qy_" + k);
                    }
                    set("hx", "vars.head == vars.tail ? vars.ax_" + r + " : vars.hx");
                    set("hy", "vars.head == vars.tail ? vars.ay_" + r + " : vars.hy");
                    set("tail", "vars.tail - vars.head < " + QUEUE + " ? vars.tail + 1 : vars.tail");
                }
                close();
            }

            for (int h = 0; h < robots.size(); h++) {
                if (h == i) {
                    continue;
                }
                String heir = robots.get(h);
                open("adopt_" + r + "_by_" + heir, "route of " + r + " to " + heir, x - 60 + 20 * h, 640, null);
                guard(nearestFree(h, r));
                set("n", "vars.n + 1");
                set("carries_" + heir, "'" + r + "'");
                log("'SURVEILLANCE: " + heir + " (nearest) takes over the route of " + r + "'");
                cancelPatrol(heir, "taking over the route of " + r);
                set("patrol_" + heir, "'takeover_" + r + "_by_" + heir + "_' + vars.n");
                runPatrol("'" + heir + "/dispatch'", "vars.patrol_" + heir, "has(params.takeover, '" + r
                        + "') && has(params.takeover." + r + ", '" + heir + "') ? params.takeover." + r + "." + heir
                        + " : params.routes." + r);
                close();

                open("release_" + r + "_by_" + heir, heir + " lost: route of " + r + " unpatrolled again", x + 20 * h, 760, null);
                guard("vars.carries_" + heir + " == '" + r + "'");
                set("carries_" + heir, "''");
                log("'SURVEILLANCE: " + heir + " is lost with the route of " + r + "'");
                close();

                open("back_" + r + "_from_" + heir, r + " back: " + heir + " gives its route back", x + 30 + 20 * h, 520, null);
                on("battery", r + "/*");
                guard("vars.carries_" + heir + " == '" + r + "'");
                reinstate(r);
                set("carries_" + heir, "''");
                cancelPatrol(heir, "the route of " + r + " is given back");
                set("patrol_" + heir, "'patrol_" + heir + "_' + vars.n");
                runPatrol("'" + heir + "/dispatch'", "vars.patrol_" + heir, "params.routes." + heir);
                close();
            }
            open("back_" + r, r + " back", x + 30, 560, null);
            on("battery", r + "/*");
            reinstate(r);
            close();

            open("accepted_" + r, r + " took its patrol", x + 90, 620, null);
            on("Petri_Net_Accepted", r + "/dispatch");
            set("state_" + r, "'idle'");
            set("alive_" + r, "true");
            b.append("      <stop-timer name=\"rerun_").append(r).append("\"/>\n");
            log("'SURVEILLANCE: " + r + " is back: idle, patrolling its own route'");
            close();

            open("rerun_" + r, r + " patrol again", x + 120, 620, null);
            b.append("      <on timer=\"rerun_").append(r).append("\"/>\n");
            log("'SURVEILLANCE: " + r + " has not accepted its patrol yet; sending it again'");
            runPatrol("'" + r + "/dispatch'", "vars.patrol_" + r, "params.routes." + r);
            startRerun(r);
            close();

            open("alive_returning_" + r, r + " alive (returning)", x + 120, 560, null);
            on("battery", r + "/*");
            startHeartbeat(r);
            close();

            open("gone_returning_" + r, r + " gone (returning)", x + 60, 660, null);
            b.append("      <on timer=\"hb_").append(r).append("\"/>\n");
            set("state_" + r, "'lost'");
            b.append("      <stop-timer name=\"rerun_").append(r).append("\"/>\n");
            log("'SURVEILLANCE: " + r + " silent again before it took its patrol: lost'");
            close();
        }

        private void startRerun(String r) {
            b.append("      <start-timer name=\"rerun_").append(r).append("\" seconds=\"").append(RERUN_SECONDS).append("\"/>\n");
        }

        private void startHeartbeat(String r) {
            b.append("      <start-timer name=\"hb_").append(r).append("\" seconds=\"params.lost_after\"/>\n");
        }

        /** Heard again: its own patrol (re)sent until its dispatcher accepts it, which makes it idle. */
        private void reinstate(String r) {
            set("n", "vars.n + 1");
            set("state_" + r, "'returning'");
            startHeartbeat(r);
            log("'SURVEILLANCE: " + r + " is heard again: its own patrol restarted'");
            cancelPatrol(r, "restarted after the robot was lost");
            set("patrol_" + r, "'patrol_" + r + "_' + vars.n");
            runPatrol("'" + r + "/dispatch'", "vars.patrol_" + r, "params.routes." + r);
            startRerun(r);
        }

        /** Robot h is up, carries no other route, and no other such robot is nearer to lost robot r's last pose. */
        private String nearestFree(int h, String lost) {
            StringBuilder g = new StringBuilder(free(robots.get(h)));
            for (int j = 0; j < robots.size(); j++) {
                if (j != h && !robots.get(j).equals(lost)) {
                    g.append(" && (!(").append(free(robots.get(j))).append(") || ").append(away(robots.get(h), lost))
                            .append(j < h ? " < " : " <= ").append(away(robots.get(j), lost)).append(")");
                }
            }
            return g.toString();
        }

        private String free(String r) {
            return "vars.alive_" + r + " && vars.carries_" + r + " == ''";
        }

        private String away(String r, String lost) {
            String pose = pose(r, poseType);
            return "(" + pose + " != null ? distance(" + pose + ".x, " + pose + ".y, vars.lx_" + lost + ", vars.ly_" + lost
                    + ") : " + FAR + ")";
        }

        private void arc(String from, String to) {
            b.append("    <arc from=\"").append(from).append("\" to=\"").append(to).append("\"/>\n");
        }

        private void readArc(String from, String to) {
            b.append("    <arc from=\"").append(from).append("\" to=\"").append(to).append("\" kind=\"read\"/>\n");
        }

        private void arcs() {
            arc("start", "begin");
            arc("begin", "ready");
            arc("assigned", "rearm");
            arc("rearm", "ready");
            for (String t : new String[] {"queue_alarm", "drop_alarm"}) {
                arc("ready", t);
                arc(t, "assigned");
            }
            for (String r : robots) {
                arc("begin", "idle_" + r);
                arc("idle_" + r, "alarm_" + r);
                arc("ready", "alarm_" + r);
                arc("alarm_" + r, "assigned");
                arc("alarm_" + r, "investigating_" + r);
                arc("idle_" + r, "serve_" + r);
                arc("serve_" + r, "investigating_" + r);
                arc("investigating_" + r, "done_" + r);
                arc("done_" + r, "idle_" + r);
                arc("idle_" + r, "low_" + r);
                arc("low_" + r, "docking_" + r);
                arc("docking_" + r, "docked_" + r);
                arc("docked_" + r, "idle_" + r);
                arc("begin", "waiting_" + r);
                arc("waiting_" + r, "heard_" + r);
                arc("heard_" + r, "up_" + r);
                readArc("up_" + r, "alive_" + r);
                for (String activity : new String[] {"idle", "investigating", "docking"}) {
                    String gone = "gone_" + activity + "_" + r;
                    arc("up_" + r, gone);
                    arc(activity + "_" + r, gone);
                    arc(gone, "lost_" + r);
                    arc(gone, "orphan_" + r);
                }
                for (String heir : robots) {
                    if (heir.equals(r)) {
                        continue;
                    }
                    String adopt = "adopt_" + r + "_by_" + heir;
                    arc("orphan_" + r, adopt);
                    readArc("up_" + heir, adopt);
                    arc(adopt, "carried_" + r);
                    String release = "release_" + r + "_by_" + heir;
                    arc("carried_" + r, release);
                    readArc("lost_" + heir, release);
                    arc(release, "orphan_" + r);
                    String back = "back_" + r + "_from_" + heir;
                    arc("lost_" + r, back);
                    arc("carried_" + r, back);
                    arc(back, "returning_" + r);
                }
                arc("lost_" + r, "back_" + r);
                arc("orphan_" + r, "back_" + r);
                arc("back_" + r, "returning_" + r);
                arc("returning_" + r, "accepted_" + r);
                arc("accepted_" + r, "up_" + r);
                arc("accepted_" + r, "idle_" + r);
                arc("returning_" + r, "rerun_" + r);
                arc("rerun_" + r, "returning_" + r);
                readArc("returning_" + r, "alive_returning_" + r);
                arc("returning_" + r, "gone_returning_" + r);
                arc("gone_returning_" + r, "lost_" + r);
                arc("gone_returning_" + r, "orphan_" + r);
            }
        }
    }
}
