<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="BROKEN">
  <places>
    <place id="p1" marked="true">
      <log>'x'.getClass()</log>
    </place>
  </places>
</net>
