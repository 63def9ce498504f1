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
