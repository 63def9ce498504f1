<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="GO_POINT_SIMPLE">
  <description>The paper's simple GO POINT: plan a path to (x, y), follow it, end when the base stops.</description>
  <parameters>
    <param name="x" type="number"/>
    <param name="y" type="number"/>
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
      <publish type="follow_path"/>
    </place>
    <place id="end" name="END" final="true" x="80" y="260"/>
  </places>
  <transitions>
    <transition id="path" name="Path" x="80" y="110">
      <on type="navigator_plan"/>
    </transition>
    <transition id="stop" name="STOP" x="80" y="210">
      <on type="autonomous_stopped"/>
      <set var="return">msg.reached ? 'reached' : 'not_reached'</set>
    </transition>
  </transitions>
  <arcs>
    <arc from="set_goal" to="path"/>
    <arc from="path" to="go"/>
    <arc from="go" to="stop"/>
    <arc from="stop" to="end"/>
  </arcs>
</net>
