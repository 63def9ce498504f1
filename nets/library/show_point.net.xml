<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="SHOW_POINT">
  <description>Go to (x, y) with GO_POINT as sub-net PN1, then say a text and face people in parallel; return 'ok' or 'error'.</description>
  <parameters>
    <param name="x" type="number"/>
    <param name="y" type="number"/>
    <param name="text" type="string" default="'Here it is.'"/>
  </parameters>
  <variables>
    <var name="return" type="string" initial="'none'"/>
  </variables>
  <places>
    <place id="go_point" name="GO_POINT" marked="true" x="120" y="60">
      <run net="GO_POINT" id="'PN1'">
        <arg name="x">params.x</arg>
        <arg name="y">params.y</arg>
      </run>
    </place>
    <place id="say" name="Say" x="60" y="200">
      <publish type="say_text">
        <field name="text">params.text</field>
      </publish>
    </place>
    <place id="face" name="Face" x="180" y="200">
      <publish type="face_people"/>
    </place>
    <place id="said" name="Said" x="60" y="300"/>
    <place id="faced" name="Faced" x="180" y="300"/>
    <place id="end" name="END" final="true" x="120" y="400"/>
  </places>
  <transitions>
    <transition id="ok" name="OK" x="80" y="130">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'PN1' &amp;&amp; msg.status == 'ok' &amp;&amp; msg.result == 'reached'</guard>
    </transition>
    <transition id="error" name="ERROR" x="240" y="130">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'PN1' &amp;&amp; !(msg.status == 'ok' &amp;&amp; msg.result == 'reached')</guard>
      <set var="return">'error'</set>
      <log>'SHOW_POINT: GO_POINT ended with status ' + msg.status + ', result ' + msg.result</log>
    </transition>
    <transition id="say_done" name="Said" x="60" y="250">
      <on type="say_done"/>
    </transition>
    <transition id="face_done" name="Faced" x="180" y="250">
      <on type="face_done"/>
    </transition>
    <transition id="stop" name="STOP" x="120" y="350">
      <set var="return">'ok'</set>
    </transition>
  </transitions>
  <arcs>
    <arc from="go_point" to="ok"/>
    <arc from="go_point" to="error"/>
    <arc from="ok" to="say"/>
    <arc from="ok" to="face"/>
    <arc from="say" to="say_done"/>
    <arc from="say_done" to="said"/>
    <arc from="face" to="face_done"/>
    <arc from="face_done" to="faced"/>
    <arc from="said" to="stop"/>
    <arc from="faced" to="stop"/>
    <arc from="stop" to="end"/>
    <arc from="error" to="end"/>
  </arcs>
</net>
