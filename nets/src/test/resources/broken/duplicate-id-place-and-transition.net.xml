<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="BROKEN">
  <places>
    <place id="p1" marked="true"/>
    <place id="p2" final="true"/>
  </places>
  <transitions>
    <transition id="p2"/>
  </transitions>
</net>
