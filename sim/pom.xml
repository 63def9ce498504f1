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
  <artifactId>robograph-sim</artifactId>
  <name>RoboGraph simulator and demo</name>

  <dependencies>
    <dependency><groupId>org.robograph</groupId><artifactId>robograph-robot-agent</artifactId></dependency>
    <!-- the embedded broker of a simulated run, the dispatcher and the nets library -->
    <dependency><groupId>org.robograph</groupId><artifactId>jipc-broker</artifactId></dependency>
    <dependency><groupId>org.robograph</groupId><artifactId>robograph-dispatch</artifactId></dependency>
    <dependency><groupId>org.robograph</groupId><artifactId>robograph-nets</artifactId></dependency>
    <dependency><groupId>com.fasterxml.jackson.dataformat</groupId><artifactId>jackson-dataformat-yaml</artifactId></dependency>
    <dependency><groupId>info.picocli</groupId><artifactId>picocli</artifactId></dependency>
  </dependencies>

  <build>
    <resources>
      <resource><directory>src/main/resources</directory></resource>
      <!-- the shipped worlds, on the class path as worlds/*.yaml -->
      <resource>
        <directory>worlds</directory>
        <targetPath>worlds</targetPath>
      </resource>
    </resources>
  </build>
</project>
