<?xml version="1.0" encoding="UTF-8"?>
<net xmlns="urn:robograph:net:1" name="BROKEN">
  <places><place id="a" name="A" bogus="1"/></places>
</net>
