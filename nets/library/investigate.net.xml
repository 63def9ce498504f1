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
