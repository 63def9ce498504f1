package org.robograph.agent.app;

import java.util.Objects;
import java.util.Optional;

/**
 * What every module of one robot shares: the robot's name, where the broker is, the robot's time, and
 * the worker threads its modules run on ({@link AgentThreads#shared()} unless given).
 */
public record ModuleContext(String robot, String brokerHost, int brokerPort, Optional<String> token, RobotTime time,
                            AgentThreads threads) {
    public ModuleContext {
        Objects.requireNonNull(robot, "robot");
        Objects.requireNonNull(brokerHost, "brokerHost");
        Objects.requireNonNull(token, "token");
        Objects.requireNonNull(time, "time");
        Objects.requireNonNull(threads, "threads");
        if (!robot.matches("[A-Za-z0-9_.-]+")) {
            throw new IllegalArgumentException("robot name must be one name segment ([A-Za-z0-9_.-]+), got '" + robot + "'");
        }
    }

    /** On the process-wide {@link AgentThreads#shared() workers}. */
    public ModuleContext(String robot, String brokerHost, int brokerPort, Optional<String> token, RobotTime time) {
        this(robot, brokerHost, brokerPort, token, time, AgentThreads.shared());
    }

    /** The JIPC client name of module {@code module}: {@code robot/module}. */
    public String clientName(String module) {
        return robot + "/" + module;
    }

    /** The sender pattern of this robot's modules. */
    public String ownMessages() {
        return robot + "/*";
    }
}
