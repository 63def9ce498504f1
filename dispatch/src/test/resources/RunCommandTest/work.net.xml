<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="WORK">
  <parameters>
    <param name="tag" type="string" default="'w'"/>
  </parameters>
  <places>
    <place id="busy" name="Busy" marked="true">
      <publish type="working"><field name="tag">params.tag</field></publish>
    </place>
    <place id="end" name="End" final="true"/>
  </places>
  <transitions>
    <transition id="done" name="Done">
      <on type="done"/>
      <guard>msg.tag == params.tag</guard>
    </transition>
  </transitions>
  <arcs>
    <arc from="busy" to="done"/>
    <arc from="done" to="end"/>
  </arcs>
</net>
