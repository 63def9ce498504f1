<configuration>
  <!-- used by BrokerCli (set via logback.configurationFile) so that no logback.xml lands on other modules' class path -->
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%d{HH:mm:ss.SSS} %-5level %logger{0} %msg%n</pattern></encoder>
  </appender>
  <logger name="io.netty" level="WARN"/>
  <root level="${jipc.log.level:-INFO}"><appender-ref ref="STDERR"/></root>
</configuration>
