<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="BROKEN">
  <parameters>
    <param name="timeout" type="number" default="'soon'"/>
  </parameters>
  <places>
    <place id="p1" marked="true"/>
    <place id="p2" final="true"/>
  </places>
</net>
