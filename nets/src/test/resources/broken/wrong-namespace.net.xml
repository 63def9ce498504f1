<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:2" name="BROKEN">
  <places>
    <place id="p1" marked="true"/>
    <place id="p2" final="true"/>
  </places>
</net>
