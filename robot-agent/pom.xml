<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.robograph</groupId>
    <artifactId>robograph-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <relativePath>../pom.xml</relativePath>
  </parent>
  <artifactId>robograph-robot-agent</artifactId>
  <name>RoboGraph robot agent</name>

  <dependencies>
    <dependency><groupId>org.robograph</groupId><artifactId>robograph-dispatch</artifactId></dependency>
    <!-- used directly: the JIPC client for every module, the nets library for the robot's dispatcher -->
    <dependency><groupId>org.robograph</groupId><artifactId>jipc-broker</artifactId></dependency>
    <dependency><groupId>org.robograph</groupId><artifactId>robograph-nets</artifactId></dependency>
    <dependency><groupId>net.java.dev.jna</groupId><artifactId>jna</artifactId></dependency>
    <dependency><groupId>org.slf4j</groupId><artifactId>slf4j-api</artifactId></dependency>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
  </dependencies>
</project>
