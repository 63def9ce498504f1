package org.robograph.bench.fleet;

import java.util.List;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/**
 * The fleet net of the benchmark ({@code FLEET_PATROL}), generated per robot list and linear in its size:
 * at start it sends every robot a serial PATROL over {@code params.routes.rN}; per robot it keeps
 * {@code waiting_rN / up_rN / lost_rN} from the robot's {@code battery} (1 Hz, the heartbeat the
 * surveillance net uses, timer {@code hb_rN} of {@code params.lost_after} s); an {@code intrusion_alarm}
 * within {@code params.near} m of a robot's latest {@code ground_truth} is logged for that robot, so the
 * fleet dispatcher follows every robot's pose as the surveillance net does. (The demo's SURVEILLANCE net
 * compares every robot with every other one, and for 50 robots its XML is beyond the 16 MiB the net reader
 * accepts.)
 */
final class FleetPatrolNet {
    static final String NAME = "FLEET_PATROL";

    private FleetPatrolNet() {
    }

    static PetriNet forRobots(List<String> robots) {
        return NetReader.read(xml(robots), "generated " + NAME + " for " + robots.size() + " robots");
    }

    static String xml(List<String> robots) {
        StringBuilder b = new StringBuilder();
        b.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        b.append("<net xmlns=\"urn:robograph:net:1\" name=\"").append(NAME).append("\">\n");
        b.append("  <description>Benchmark fleet net: every robot patrols its route; liveness from battery; alarms near a robot logged.</description>\n");
        b.append("  <parameters>\n");
        b.append("    <param name=\"routes\" type=\"map\"/>\n");
        b.append("    <param name=\"lost_after\" type=\"number\" default=\"30\"/>\n");
        b.append("    <param name=\"near\" type=\"number\" default=\"3\"/>\n");
        b.append("  </parameters>\n");
        b.append("  <variables>\n    <var name=\"lost\" type=\"integer\" initial=\"0\"/>\n  </variables>\n");
        b.append("  <places>\n");
        b.append("    <place id=\"start\" name=\"Start patrols\" marked=\"true\" x=\"60\" y=\"40\">\n");
        for (String r : robots) {
            b.append("      <run net=\"PATROL\" id=\"'patrol_").append(r).append("'\" to=\"'").append(r)
                    .append("/dispatch'\" mode=\"serial\" priority=\"0\">\n");
            b.append("        <arg name=\"points\">params.routes.").append(r).append("</arg>\n");
            b.append("      </run>\n");
        }
        b.append("    </place>\n");
        b.append("    <place id=\"patrolling\" name=\"Patrolling\" x=\"60\" y=\"160\"/>\n");
        int x = 160;
        for (String r : robots) {
            b.append("    <place id=\"waiting_").append(r).append("\" name=\"").append(r).append(" not heard yet\" marked=\"true\" x=\"")
                    .append(x).append("\" y=\"40\"/>\n");
            b.append("    <place id=\"up_").append(r).append("\" name=\"").append(r).append(" up\" x=\"").append(x).append("\" y=\"160\"/>\n");
            b.append("    <place id=\"lost_").append(r).append("\" name=\"").append(r).append(" lost\" x=\"").append(x).append("\" y=\"280\"/>\n");
            x += 120;
        }
        b.append("  </places>\n");
        b.append("  <transitions>\n");
        b.append("    <transition id=\"begin\" name=\"Begin\" x=\"60\" y=\"100\"/>\n");
        x = 160;
        for (String r : robots) {
            String from = "'" + r + "/*'";
            b.append("    <transition id=\"heard_").append(r).append("\" name=\"").append(r).append(" heard\" x=\"").append(x).append("\" y=\"100\">\n");
            b.append("      <on type=\"battery\" from=\"").append(r).append("/*\"/>\n");
            b.append("      <start-timer name=\"hb_").append(r).append("\" seconds=\"params.lost_after\"/>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"alive_").append(r).append("\" name=\"").append(r).append(" alive\" x=\"").append(x + 40).append("\" y=\"160\">\n");
            b.append("      <on type=\"battery\" from=\"").append(r).append("/*\"/>\n");
            b.append("      <start-timer name=\"hb_").append(r).append("\" seconds=\"params.lost_after\"/>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"gone_").append(r).append("\" name=\"").append(r).append(" gone\" x=\"").append(x).append("\" y=\"220\">\n");
            b.append("      <on timer=\"hb_").append(r).append("\"/>\n");
            b.append("      <set var=\"lost\">vars.lost + 1</set>\n");
            b.append("      <log>'FLEET_PATROL: ").append(r).append(" lost'</log>\n");
            b.append("    </transition>\n");
            b.append("    <transition id=\"near_").append(r).append("\" name=\"alarm near ").append(r).append("\" x=\"").append(x + 40).append("\" y=\"220\">\n");
            b.append("      <on type=\"intrusion_alarm\"/>\n");
            b.append("      <guard>last('ground_truth', ").append(from).append(") != null &amp;&amp; distance(last('ground_truth', ")
                    .append(from).append(").x, last('ground_truth', ").append(from).append(").y, msg.x, msg.y) &lt;= params.near</guard>\n");
            b.append("      <log>'FLEET_PATROL: alarm at ' + msg.x + ', ' + msg.y + ' near ").append(r).append("'</log>\n");
            b.append("    </transition>\n");
            x += 120;
        }
        b.append("  </transitions>\n");
        b.append("  <arcs>\n");
        b.append("    <arc from=\"start\" to=\"begin\"/>\n");
        b.append("    <arc from=\"begin\" to=\"patrolling\"/>\n");
        for (String r : robots) {
            b.append("    <arc from=\"waiting_").append(r).append("\" to=\"heard_").append(r).append("\"/>\n");
            b.append("    <arc from=\"heard_").append(r).append("\" to=\"up_").append(r).append("\"/>\n");
            b.append("    <arc from=\"up_").append(r).append("\" to=\"alive_").append(r).append("\" kind=\"read\"/>\n");
            b.append("    <arc from=\"up_").append(r).append("\" to=\"gone_").append(r).append("\"/>\n");
            b.append("    <arc from=\"gone_").append(r).append("\" to=\"lost_").append(r).append("\"/>\n");
            b.append("    <arc from=\"up_").append(r).append("\" to=\"near_").append(r).append("\" kind=\"read\"/>\n");
        }
        b.append("  </arcs>\n");
        b.append("</net>\n");
        return b.toString();
    }
}
