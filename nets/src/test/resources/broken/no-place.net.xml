<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="BROKEN">
  <description>Nothing to mark.</description>
</net>
