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
