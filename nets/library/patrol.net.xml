<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="PATROL">
  <description>Visit params.points (a list of {x, y} maps) in a loop with GO_POINT until cancelled or told stop_patrol.</description>
  <parameters>
    <param name="points" type="list"/>
  </parameters>
  <variables>
    <var name="i" type="integer" initial="0"/>
    <var name="laps" type="integer" initial="0"/>
    <var name="return" type="string" initial="'none'"/>
  </variables>
  <places>
    <place id="start" name="Start" marked="true" x="120" y="40"/>
    <place id="go" name="Go to point" x="120" y="160">
      <run net="GO_POINT" id="'PATROL_GO'">
        <arg name="x">params.points[vars.i].x</arg>
        <arg name="y">params.points[vars.i].y</arg>
      </run>
    </place>
    <place id="end" name="END" final="true" x="120" y="300"/>
  </places>
  <transitions>
    <transition id="begin" name="Begin" x="80" y="100">
      <guard>count(params.points) > 0</guard>
    </transition>
    <transition id="no_points" name="No points" x="240" y="100">
      <guard>count(params.points) == 0</guard>
      <set var="return">'no_points'</set>
    </transition>
    <transition id="arrived" name="Next point" x="220" y="160">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'PATROL_GO'</guard>
      <log>'PATROL: point ' + vars.i + ' ' + msg.status + ' ' + msg.result</log>
      <set var="laps">vars.i + 1 == count(params.points) ? vars.laps + 1 : vars.laps</set>
      <set var="i">(vars.i + 1) % count(params.points)</set>
    </transition>
    <transition id="stop" name="Stop" x="120" y="230">
      <on type="stop_patrol"/>
      <cancel id="'PATROL_GO'"/>
      <set var="return">'stopped'</set>
    </transition>
  </transitions>
  <arcs>
    <arc from="start" to="begin"/>
    <arc from="begin" to="go"/>
    <arc from="start" to="no_points"/>
    <arc from="no_points" to="end"/>
    <arc from="go" to="arrived"/>
    <arc from="arrived" to="go"/>
    <arc from="go" to="stop"/>
    <arc from="stop" to="end"/>
  </arcs>
</net>
