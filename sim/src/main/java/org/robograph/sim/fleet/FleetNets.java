package org.robograph.sim.fleet;

import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.dispatch.NetSource;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/**
 * The robot-level nets the fleet sends: INVESTIGATE (go to an alarm, warn, report {@code investigation_done})
 * and DOCK (go to the dock, charge), both driving with GO_POINT_GOAL (GO_POINT whose {@code path} transition
 * checks that the plan answers its own goal: a task that preempts another would otherwise take the plan
 * of the preempted task's last {@code set_goal} for its own); TOUR (SHOW_POINT for each stand of a list, the
 * guide robot) and the fleet-level GUIDED_TOUR that sends it to a robot. They belong in {@code nets/library}; they live here until the nets
 * module's {@code NetLibraryTest} (which pins the built-in names) is updated to accept them.
 */
public final class FleetNets {
    public static final String INVESTIGATE_XML = """
<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="INVESTIGATE">
  <description>Go to an alarm at (x, y) with GO_POINT, say a warning there, report investigation_done{x, y, result}; return 'reached' or GO_POINT's failure.</description>
  <parameters>
    <param name="x" type="number"/>
    <param name="y" type="number"/>
    <param name="text" type="string" default="'Warning: this area is restricted. Security has been notified.'"/>
  </parameters>
  <variables>
    <var name="return" type="string" initial="'none'"/>
  </variables>
  <places>
    <place id="go" name="Go to alarm" marked="true" x="120" y="60">
      <run net="GO_POINT_GOAL" id="'INV_GO'">
        <arg name="x">params.x</arg>
        <arg name="y">params.y</arg>
      </run>
    </place>
    <place id="warn" name="Warn" x="120" y="200">
      <publish type="say_text">
        <field name="text">params.text</field>
      </publish>
    </place>
    <place id="end" name="END" final="true" x="120" y="340">
      <publish type="investigation_done">
        <field name="x">params.x</field>
        <field name="y">params.y</field>
        <field name="result">vars.return</field>
      </publish>
    </place>
  </places>
  <transitions>
    <transition id="arrived" name="Arrived" x="120" y="130">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'INV_GO'</guard>
      <set var="return">msg.status == 'ok' ? msg.result : msg.status</set>
    </transition>
    <transition id="said" name="Said" x="120" y="270">
      <on type="say_done"/>
    </transition>
  </transitions>
  <arcs>
    <arc from="go" to="arrived"/>
    <arc from="arrived" to="warn"/>
    <arc from="warn" to="said"/>
    <arc from="said" to="end"/>
  </arcs>
</net>
""";

    public static final String DOCK_XML = """
<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="DOCK">
  <description>Drive to the dock at (x, y) with GO_POINT, charge until battery.percent reaches charge_to (and at least min_seconds), return 'charged'; 'not_reached' when the dock cannot be reached, 'not_charging' when, after three tries, no charge starts within 30 s at the dock (each try drives to the dock again).</description>
  <parameters>
    <param name="x" type="number"/>
    <param name="y" type="number"/>
    <param name="charge_to" type="number" default="80"/>
    <param name="min_seconds" type="number" default="0"/>
  </parameters>
  <variables>
    <var name="return" type="string" initial="'none'"/>
    <var name="tries" type="integer" initial="1"/>
  </variables>
  <places>
    <place id="go" name="Go to dock" marked="true" x="120" y="60">
      <run net="GO_POINT_GOAL" id="'DOCK_GO'">
        <arg name="x">params.x</arg>
        <arg name="y">params.y</arg>
      </run>
    </place>
    <place id="charge" name="Charging" x="120" y="200">
      <start-timer name="charge" seconds="3600"/>
      <start-timer name="no_charge" seconds="30"/>
    </place>
    <place id="end" name="END" final="true" x="120" y="340"/>
  </places>
  <transitions>
    <transition id="docked" name="Docked" x="80" y="130">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'DOCK_GO' &amp;&amp; msg.status == 'ok' &amp;&amp; msg.result == 'reached'</guard>
    </transition>
    <transition id="not_docked" name="Not docked" x="220" y="130">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'DOCK_GO' &amp;&amp; !(msg.status == 'ok' &amp;&amp; msg.result == 'reached')</guard>
      <set var="return">'not_reached'</set>
    </transition>
    <transition id="charging" name="Charging" x="60" y="270">
      <on type="battery"/>
      <guard>msg.charging</guard>
      <stop-timer name="no_charge"/>
    </transition>
    <transition id="charged" name="Charged" x="120" y="270">
      <on type="battery"/>
      <guard>msg.charging &amp;&amp; msg.percent >= params.charge_to &amp;&amp; timer.elapsed('charge') >= params.min_seconds</guard>
      <set var="return">'charged'</set>
    </transition>
    <transition id="no_charge" name="No charge" x="220" y="270">
      <on timer="no_charge"/>
      <guard>vars.tries >= 3</guard>
      <set var="return">'not_charging'</set>
    </transition>
    <transition id="retry" name="Retry" x="220" y="130">
      <on timer="no_charge"/>
      <guard>vars.tries &lt; 3</guard>
      <set var="tries">vars.tries + 1</set>
      <log>'DOCK: not charging at the dock, try ' + vars.tries</log>
    </transition>
  </transitions>
  <arcs>
    <arc from="go" to="docked"/>
    <arc from="docked" to="charge"/>
    <arc from="go" to="not_docked"/>
    <arc from="not_docked" to="end"/>
    <arc from="charge" to="charging" kind="read"/>
    <arc from="charge" to="charged"/>
    <arc from="charged" to="end"/>
    <arc from="charge" to="no_charge"/>
    <arc from="no_charge" to="end"/>
    <arc from="charge" to="retry"/>
    <arc from="retry" to="go"/>
  </arcs>
</net>
""";

    public static final String GO_POINT_GOAL_XML = """
<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="GO_POINT_GOAL">
  <description>GO_POINT that takes only the navigator_plan answering its own set_goal (msg.goal = (x, y)), so that a plan still on its way for a task this one preempted is not taken for its own; return 'reached', 'not_reached' or 'timeout'.</description>
  <parameters>
    <param name="x" type="number"/>
    <param name="y" type="number"/>
    <param name="timeout" type="number" default="120"/>
  </parameters>
  <variables>
    <var name="return" type="string" initial="'none'"/>
  </variables>
  <places>
    <place id="set_goal" name="Set Goal" marked="true" x="80" y="60">
      <publish type="set_goal">
        <field name="x">params.x</field>
        <field name="y">params.y</field>
      </publish>
    </place>
    <place id="go" name="Go" x="80" y="160">
      <publish type="follow_path">
        <field name="x">params.x</field>
        <field name="y">params.y</field>
      </publish>
    </place>
    <place id="end" name="END" final="true" x="80" y="280"/>
  </places>
  <transitions>
    <transition id="path" name="Path" x="80" y="110">
      <on type="navigator_plan"/>
      <guard>msg.ok &amp;&amp; has(msg, 'goal') &amp;&amp; distance(msg.goal.x, msg.goal.y, params.x, params.y) &lt; 0.001</guard>
      <start-timer name="go" seconds="params.timeout"/>
    </transition>
    <transition id="no_path" name="No Path" x="160" y="110">
      <on type="navigator_plan"/>
      <guard>!msg.ok &amp;&amp; has(msg, 'goal') &amp;&amp; distance(msg.goal.x, msg.goal.y, params.x, params.y) &lt; 0.001</guard>
      <set var="return">'not_reached'</set>
    </transition>
    <transition id="stop" name="STOP" x="20" y="220">
      <on type="autonomous_stopped"/>
      <guard>msg.reached</guard>
      <set var="return">'reached'</set>
    </transition>
    <transition id="no_goal" name="No Goal" x="80" y="220">
      <on type="autonomous_stopped"/>
      <guard>!msg.reached</guard>
      <set var="return">'not_reached'</set>
    </transition>
    <transition id="time_out" name="Time out" x="140" y="220">
      <on timer="go"/>
      <set var="return">'timeout'</set>
      <publish type="stop_robot"/>
    </transition>
  </transitions>
  <arcs>
    <arc from="set_goal" to="path"/>
    <arc from="path" to="go"/>
    <arc from="set_goal" to="no_path"/>
    <arc from="no_path" to="end"/>
    <arc from="go" to="stop"/>
    <arc from="go" to="no_goal"/>
    <arc from="go" to="time_out"/>
    <arc from="stop" to="end"/>
    <arc from="no_goal" to="end"/>
    <arc from="time_out" to="end"/>
  </arcs>
</net>
""";

    public static final String TOUR_XML = """
<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="TOUR">
  <description>Guide a visit: SHOW_POINT (go, say the text, face people) for each stand of params.stands ({x, y, text}), in order; return the number of stands shown ('ok').</description>
  <parameters>
    <param name="stands" type="list"/>
  </parameters>
  <variables>
    <var name="i" type="integer" initial="0"/>
    <var name="shown" type="integer" initial="0"/>
    <var name="return" type="integer" initial="0"/>
  </variables>
  <places>
    <place id="start" name="Start" marked="true" x="120" y="40"/>
    <place id="show" name="Show stand" x="120" y="160">
      <run net="SHOW_POINT" id="'TOUR_SHOW'">
        <arg name="x">params.stands[vars.i].x</arg>
        <arg name="y">params.stands[vars.i].y</arg>
        <arg name="text">params.stands[vars.i].text</arg>
      </run>
    </place>
    <place id="end" name="END" final="true" x="120" y="300"/>
  </places>
  <transitions>
    <transition id="begin" name="Begin" x="80" y="100">
      <guard>count(params.stands) > 0</guard>
    </transition>
    <transition id="no_stands" name="No stands" x="240" y="100">
      <guard>count(params.stands) == 0</guard>
    </transition>
    <!-- done is tried first: next re-enters show, so done would otherwise see the same End_Petri_Net -->
    <transition id="next" name="Next stand" x="220" y="160">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'TOUR_SHOW' &amp;&amp; vars.i + 1 &lt; count(params.stands)</guard>
      <set var="shown">msg.status == 'ok' &amp;&amp; msg.result == 'ok' ? vars.shown + 1 : vars.shown</set>
      <log>'TOUR: stand ' + vars.i + ' ' + msg.status + ' ' + msg.result</log>
      <set var="i">vars.i + 1</set>
    </transition>
    <transition id="done" name="Done" x="120" y="230" priority="1">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'TOUR_SHOW' &amp;&amp; vars.i + 1 >= count(params.stands)</guard>
      <set var="shown">msg.status == 'ok' &amp;&amp; msg.result == 'ok' ? vars.shown + 1 : vars.shown</set>
      <set var="return">vars.shown</set>
    </transition>
  </transitions>
  <arcs>
    <arc from="start" to="begin"/>
    <arc from="begin" to="show"/>
    <arc from="start" to="no_stands"/>
    <arc from="no_stands" to="end"/>
    <arc from="show" to="next"/>
    <arc from="next" to="show"/>
    <arc from="show" to="done"/>
    <arc from="done" to="end"/>
  </arcs>
</net>
""";

    public static final String GUIDED_TOUR_XML = """
<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="GUIDED_TOUR">
  <description>Fleet level: send params.robot a serial TOUR of params.stands and wait for it to end; return its result.</description>
  <parameters>
    <param name="robot" type="string"/>
    <param name="stands" type="list"/>
  </parameters>
  <variables>
    <var name="return" type="any" initial="null"/>
  </variables>
  <places>
    <place id="touring" name="Touring" marked="true" x="120" y="60">
      <run net="TOUR" id="'tour_' + params.robot" to="params.robot + '/dispatch'" mode="serial" priority="0">
        <arg name="stands">params.stands</arg>
      </run>
    </place>
    <place id="end" name="END" final="true" x="120" y="200"/>
  </places>
  <transitions>
    <transition id="ended" name="Tour ended" x="120" y="130">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'tour_' + params.robot</guard>
      <set var="return">msg.result</set>
    </transition>
  </transitions>
  <arcs>
    <arc from="touring" to="ended"/>
    <arc from="ended" to="end"/>
  </arcs>
</net>
""";

    private static final Map<String, PetriNet> NETS = Map.of(
            "TOUR", NetReader.read(TOUR_XML, "FleetNets.TOUR"),
            "GUIDED_TOUR", NetReader.read(GUIDED_TOUR_XML, "FleetNets.GUIDED_TOUR"),
            "GO_POINT_GOAL", NetReader.read(GO_POINT_GOAL_XML, "FleetNets.GO_POINT_GOAL"),
            "INVESTIGATE", NetReader.read(INVESTIGATE_XML, "FleetNets.INVESTIGATE"),
            "DOCK", NetReader.read(DOCK_XML, "FleetNets.DOCK"));

    private FleetNets() {
    }

    public static Optional<PetriNet> find(String name) {
        return Optional.ofNullable(NETS.get(name));
    }

    /** INVESTIGATE and DOCK, then the built-in library (a newer built-in wins once the nets move there). */
    public static NetSource withLibrary() {
        return new LibraryNetSource(NetLibrary.builtIn()).orElse(FleetNets::find);
    }
}
