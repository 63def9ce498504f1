package org.robograph.sim.fleet;

import java.util.List;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/**
 * The fleet-level SURVEILLANCE net for a list of robots, generated because its places are per robot:
 * for each robot {@code rN} the places {@code idle_rN} (available: patrolling, may be sent to an alarm),
 * {@code investigating_rN} and {@code docking_rN}, so the net's marking shows who is busy.
 *
 * <p>At start it sends each robot a serial PATROL (priority 0) over its route ({@code params.routes.rN}).
 * An {@code intrusion_alarm{x,y}} sends the <em>nearest idle</em> robot a serial INVESTIGATE of priority 5
 * (which suspends its patrol); its {@code investigation_done} makes it idle again (the patrol resumes by
 * itself, the dispatcher's suspend/resume). A {@code battery} below {@code params.dock_below.rN} while idle
 * sends a serial DOCK of priority 10. One alarm goes to one robot: every {@code alarm_rN} takes the mark of
 * {@code ready} (so once one has fired the others are disabled for that message) and the immediate
 * {@code rearm} puts it back in the same step. An alarm while no robot is idle is not queued (dropped).
 * Liveness: a robot's first {@code battery} (1 Hz) moves it from {@code waiting_rN} to {@code up_rN} and
 * starts its timer {@code hb_rN}, every later one restarts it; silent for
 * {@code params.lost_after} seconds, the robot moves from {@code up_rN} to {@code lost_rN}, is never chosen
 * again, and the next robot in the list has its own patrol cancelled and gets a PATROL over
 * {@code params.takeover.rN} (its own route followed by the lost one's, when given) or else the lost route. "Nearest" compares {@code distance(...)} of each idle robot's latest
 * {@code robot_pose} ({@code last('robot_pose', 'rN/*')}); ties go to the robot listed first.
 */
public final class SurveillanceNet {
    public static final String NAME = "SURVEILLANCE";
    public static final int INVESTIGATE_PRIORITY = 5;
    public static final int DOCK_PRIORITY = 10;
    /** The pose type the library copy uses. */
    public static final String ROBOT_POSE = "robot_pose";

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
        StringBuilder b = new StringBuilder();
        b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        b.append("<net xmlns=\"urn:robograph:net:1\" name=\"").append(NAME).append("\">\n");
        b.append("  <description>Fleet level (scope *): every robot patrols its route; an intrusion_alarm{x,y} sends the nearest idle robot to INVESTIGATE (its patrol is suspended and resumes after); a low battery sends an idle robot to DOCK. One idle/investigating/docking place per robot: ")
                .append(String.join(", ", robots)).append(".</description>\n");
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
        b.append("  <variables>\n");
        b.append("    <var name=\"n\" type=\"integer\" initial=\"0\"/>\n");
        for (String r : robots) {
            b.append("    <var name=\"state_").append(r).append("\" type=\"string\" initial=\"'idle'\"/>\n");
        }
        b.append("  </variables>\n");
        b.append("  <places>\n");
        b.append("    <place id=\"start\" name=\"Start patrols\" marked=\"true\" x=\"60\" y=\"40\">\n");
        for (String r : robots) {
            b.append("      <run net=\"PATROL\" id=\"'patrol_").append(r).append("'\" to=\"'").append(r)
                    .append("/dispatch'\" mode=\"serial\" priority=\"0\">\n");
            b.append("        <arg name=\"points\">params.routes.").append(r).append("</arg>\n");
            b.append("      </run>\n");
        }
        b.append("    </place>\n");
        b.append("    <place id=\"ready\" name=\"Ready for alarms\" x=\"60\" y=\"160\"/>\n");
        b.append("    <place id=\"assigned\" name=\"Alarm assigned\" x=\"60\" y=\"300\"/>\n");
        for (int i = 0; i < robots.size(); i++) {
            String r = robots.get(i);
            int x = 120 + 240 * i;
            b.append("    <place id=\"idle_").append(r).append("\" name=\"").append(r).append(" idle\" x=\"").append(x)
                    .append("\" y=\"160\"/>\n");
            b.append("    <place id=\"investigating_").append(r).append("\" name=\"").append(r)
                    .append(" investigating\" x=\"").append(x - 60).append("\" y=\"300\"/>\n");
            b.append("    <place id=\"docking_").append(r).append("\" name=\"").append(r).append(" docking\" x=\"")
                    .append(x + 60).append("\" y=\"300\"/>\n");
            b.append("    <place id=\"waiting_").append(r).append("\" name=\"").append(r).append(" not heard yet\" x=\"")
                    .append(x - 60).append("\" y=\"440\"/>\n");
            b.append("    <place id=\"up_").append(r).append("\" name=\"").append(r).append(" up\" x=\"").append(x)
                    .append("\" y=\"440\"/>\n");
            b.append("    <place id=\"lost_").append(r).append("\" name=\"").append(r).append(" lost\" x=\"").append(x)
                    .append("\" y=\"560\"/>\n");
        }
        b.append("  </places>\n");
        b.append("  <transitions>\n");
        b.append("    <transition id=\"begin\" name=\"Begin\" x=\"60\" y=\"100\"/>\n");
        b.append("    <transition id=\"rearm\" name=\"Re-arm\" x=\"20\" y=\"230\"/>\n");
        for (int i = 0; i < robots.size(); i++) {
            String r = robots.get(i);
            int x = 120 + 240 * i;
            b.append("    <transition id=\"alarm_").append(r).append("\" name=\"Alarm: ").append(r)
                    .append(" nearest\" x=\"").append(x - 60).append("\" y=\"230\">\n");
            b.append("      <on type=\"intrusion_alarm\"/>\n");
            b.append("      <guard>").append(escape(nearestGuard(robots, i, poseType))).append("</guard>\n");
            b.append("      <set var=\"n\">vars.n + 1</set>\n");
            b.append("      <set var=\"state_").append(r).append("\">'investigating'</set>\n");
            b.append("      <log>'SURVEILLANCE: alarm at ' + msg.x + ', ' + msg.y + ' -> ").append(r).append("'</log>\n");
            b.append("      <run net=\"INVESTIGATE\" id=\"'investigate_").append(r).append("_' + vars.n\" to=\"'").append(r)
                    .append("/dispatch'\" mode=\"serial\" priority=\"").append(INVESTIGATE_PRIORITY).append("\">\n");
            b.append("        <arg name=\"x\">msg.x</arg>\n");
            b.append("        <arg name=\"y\">msg.y</arg>\n");
            b.append("      </run>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"done_").append(r).append("\" name=\"").append(r)
                    .append(" done\" x=\"").append(x - 30).append("\" y=\"370\">\n");
            b.append("      <on type=\"investigation_done\" from=\"").append(r).append("/*\"/>\n");
            b.append("      <set var=\"state_").append(r).append("\">'idle'</set>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"low_").append(r).append("\" name=\"").append(r)
                    .append(" battery low\" x=\"").append(x + 60).append("\" y=\"230\">\n");
            b.append("      <on type=\"battery\" from=\"").append(r).append("/*\"/>\n");
            b.append("      <guard>").append(escape("!msg.charging && msg.percent < params.dock_below." + r)).append("</guard>\n");
            b.append("      <set var=\"n\">vars.n + 1</set>\n");
            b.append("      <set var=\"state_").append(r).append("\">'docking'</set>\n");
            b.append("      <run net=\"DOCK\" id=\"'dock_").append(r).append("_' + vars.n\" to=\"'").append(r)
                    .append("/dispatch'\" mode=\"serial\" priority=\"").append(DOCK_PRIORITY).append("\">\n");
            b.append("        <arg name=\"x\">params.dock_x</arg>\n");
            b.append("        <arg name=\"y\">params.dock_y</arg>\n");
            b.append("        <arg name=\"charge_to\">params.charge_to.").append(r).append("</arg>\n");
            b.append("        <arg name=\"min_seconds\">params.min_charge_seconds</arg>\n");
            b.append("      </run>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"docked_").append(r).append("\" name=\"").append(r)
                    .append(" docked\" x=\"").append(x + 90).append("\" y=\"370\">\n");
            b.append("      <on type=\"End_Petri_Net\" from=\"").append(r).append("/dispatch\"/>\n");
            b.append("      <guard>msg.net == 'DOCK'</guard>\n");
            b.append("      <set var=\"state_").append(r).append("\">'idle'</set>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"alive_").append(r).append("\" name=\"").append(r)
                    .append(" alive\" x=\"").append(x + 60).append("\" y=\"500\">\n");
            b.append("      <on type=\"battery\" from=\"").append(r).append("/*\"/>\n");
            b.append("      <start-timer name=\"hb_").append(r).append("\" seconds=\"params.lost_after\"/>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"heard_").append(r).append("\" name=\"").append(r)
                    .append(" heard\" x=\"").append(x - 30).append("\" y=\"470\">\n");
            b.append("      <on type=\"battery\" from=\"").append(r).append("/*\"/>\n");
            b.append("      <start-timer name=\"hb_").append(r).append("\" seconds=\"params.lost_after\"/>\n");
            b.append("    </transition>\n");
            String heir = robots.get((i + 1) % robots.size());
            b.append("    <transition id=\"gone_").append(r).append("\" name=\"").append(r)
                    .append(" gone\" x=\"").append(x - 60).append("\" y=\"500\">\n");
            b.append("      <on timer=\"hb_").append(r).append("\"/>\n");
            b.append("      <set var=\"state_").append(r).append("\">'lost'</set>\n");
            b.append("      <log>'SURVEILLANCE: ").append(r).append(" silent for ' + params.lost_after + ' s; ")
                    .append(heir).append(" takes over its route'</log>\n");
            if (!heir.equals(r)) {
                // the heir's own patrol is cancelled, not suspended: two PATROLs on one dispatcher would share the child id PATROL_GO
                // (<cancel> goes to this dispatcher only: the request is published to the heir's dispatcher by hand)
                b.append("      <publish type=\"Cancel_Petri_Net\" to=\"'").append(heir).append("/dispatch'\">")
                        .append("<field name=\"id\">'patrol_").append(heir).append("'</field>")
                        .append("<field name=\"reason\">'taking over the route of ").append(r).append("'</field></publish>\n");
                b.append("      <run net=\"PATROL\" id=\"'takeover_").append(r).append("'\" to=\"'").append(heir)
                        .append("/dispatch'\" mode=\"serial\" priority=\"0\">\n");
                b.append("        <arg name=\"points\">has(params.takeover, '").append(r).append("') ? params.takeover.")
                        .append(r).append(" : params.routes.").append(r).append("</arg>\n");
                b.append("      </run>\n");
            }
            b.append("    </transition>\n");
        }
        b.append("  </transitions>\n");
        b.append("  <arcs>\n");
        b.append("    <arc from=\"start\" to=\"begin\"/>\n");
        b.append("    <arc from=\"begin\" to=\"ready\"/>\n");
        b.append("    <arc from=\"assigned\" to=\"rearm\"/>\n");
        b.append("    <arc from=\"rearm\" to=\"ready\"/>\n");
        for (String r : robots) {
            b.append("    <arc from=\"begin\" to=\"idle_").append(r).append("\"/>\n");
            b.append("    <arc from=\"idle_").append(r).append("\" to=\"alarm_").append(r).append("\"/>\n");
            b.append("    <arc from=\"alarm_").append(r).append("\" to=\"investigating_").append(r).append("\"/>\n");
            b.append("    <arc from=\"ready\" to=\"alarm_").append(r).append("\"/>\n");
            b.append("    <arc from=\"alarm_").append(r).append("\" to=\"assigned\"/>\n");
            b.append("    <arc from=\"investigating_").append(r).append("\" to=\"done_").append(r).append("\"/>\n");
            b.append("    <arc from=\"done_").append(r).append("\" to=\"idle_").append(r).append("\"/>\n");
            b.append("    <arc from=\"idle_").append(r).append("\" to=\"low_").append(r).append("\"/>\n");
            b.append("    <arc from=\"low_").append(r).append("\" to=\"docking_").append(r).append("\"/>\n");
            b.append("    <arc from=\"docking_").append(r).append("\" to=\"docked_").append(r).append("\"/>\n");
            b.append("    <arc from=\"docked_").append(r).append("\" to=\"idle_").append(r).append("\"/>\n");
            b.append("    <arc from=\"begin\" to=\"waiting_").append(r).append("\"/>\n");
            b.append("    <arc from=\"waiting_").append(r).append("\" to=\"heard_").append(r).append("\"/>\n");
            b.append("    <arc from=\"heard_").append(r).append("\" to=\"up_").append(r).append("\"/>\n");
            b.append("    <arc from=\"up_").append(r).append("\" to=\"alive_").append(r).append("\" kind=\"read\"/>\n");
            b.append("    <arc from=\"up_").append(r).append("\" to=\"gone_").append(r).append("\"/>\n");
            b.append("    <arc from=\"gone_").append(r).append("\" to=\"lost_").append(r).append("\"/>\n");
        }
        b.append("  </arcs>\n");
        b.append("</net>\n");
        return b.toString();
    }

    /** Robot i is idle, has a pose, and no other idle robot with a pose is nearer (ties: the earlier robot). */
    static String nearestGuard(List<String> robots, int i, String poseType) {
        StringBuilder g = new StringBuilder(eligible(robots.get(i), poseType));
        for (int j = 0; j < robots.size(); j++) {
            if (j == i) {
                continue;
            }
            g.append(" && (!(").append(eligible(robots.get(j), poseType)).append(") || ")
                    .append(distance(robots.get(i), poseType)).append(j < i ? " < " : " <= ")
                    .append(distance(robots.get(j), poseType)).append(")");
        }
        return g.toString();
    }

    private static String eligible(String r, String poseType) {
        return "vars.state_" + r + " == 'idle' && last('" + poseType + "', '" + r + "/*') != null";
    }

    private static String distance(String r, String poseType) {
        String pose = "last('" + poseType + "', '" + r + "/*')";
        return "distance(" + pose + ".x, " + pose + ".y, msg.x, msg.y)";
    }

    private static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }
}
