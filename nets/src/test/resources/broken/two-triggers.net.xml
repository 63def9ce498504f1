<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="BROKEN">
  <places>
    <place id="p1" marked="true"/>
    <place id="p2" final="true"/>
  </places>
  <transitions>
    <transition id="t1">
      <on type="navigator_plan"/>
      <on type="autonomous_stopped"/>
    </transition>
  </transitions>
  <arcs>
    <arc from="p1" to="t1"/>
    <arc from="t1" to="p2"/>
  </arcs>
</net>
