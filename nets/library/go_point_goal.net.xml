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
