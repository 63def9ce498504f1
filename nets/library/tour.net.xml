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
    <transition id="next" name="Next stand" x="220" y="160">
      <on type="End_Petri_Net"/>
      <guard>msg.id == 'TOUR_SHOW' &amp;&amp; vars.i + 1 &lt; count(params.stands)</guard>
      <set var="shown">msg.status == 'ok' &amp;&amp; msg.result == 'ok' ? vars.shown + 1 : vars.shown</set>
      <log>'TOUR: stand ' + vars.i + ' ' + msg.status + ' ' + msg.result</log>
      <set var="i">vars.i + 1</set>
    </transition>
    <transition id="done" name="Done" priority="1" x="120" y="230">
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
