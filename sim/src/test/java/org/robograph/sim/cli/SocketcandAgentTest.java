package org.robograph.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.agent.app.Agent;
import org.robograph.agent.app.CanNodes;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotTime;
import org.robograph.agent.can.CanBusSpec;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.agent.nav.RobotPose;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.nets.library.NetLibrary;
import org.robograph.sim.run.SimulatorSupportProvider;
import picocli.CommandLine;

/** Simulator and agent apart, the CAN frames crossing over TCP with the socketcand protocol, in real time. */
@Tag("socket")
class SocketcandAgentTest {

    @Test
    void velocityCommandsMoveTheRobotAndOdometryComesBackOverSocketcand() throws Exception {
        try (BrokerServer broker = BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build())) {
            SimCli sim = new SimCli();
            new CommandLine(sim).parseArgs("--world", "office", "--robot-at", "4,6,0", "--socketcand-port", "0");
            try (SimCli.Running simulated = sim.start()) {
                ModuleContext ctx = new ModuleContext("r1", "127.0.0.1", broker.port(), Optional.empty(), RobotTime.system());
                CanNodes can = CanNodes.of(CanBusSpec.parse("socketcand:127.0.0.1:" + simulated.server().port()));
                try (Agent agent = Agent.start(new Agent.Config(ctx, can, new SimulatorSupportProvider().loadMap("office"), new RobotPose(4, 6, 0), RobotGeometry.STANDARD,
                        false, new LibraryNetSource(NetLibrary.builtIn())));
                     JipcClient driver = JipcClient.builder().address("127.0.0.1", broker.port()).name("r1/test").build()) {
                    driver.connect().get(10, TimeUnit.SECONDS);
                    List<Message> poses = new CopyOnWriteArrayList<>();
                    driver.subscribe("robot_pose", "r1/*", poses::add);
                    driver.catalog().get(10, TimeUnit.SECONDS);
                    long end = System.nanoTime() + 8_000_000_000L;
                    double x = 4;
                    while (System.nanoTime() < end && x < 4.3) {
                        driver.publish("velocity_command", Map.of("v", 0.4, "w", 0.0));
                        synchronized (this) {
                            wait(100);
                        }
                        if (!poses.isEmpty()) {
                            x = ((Number) poses.get(poses.size() - 1).data().get("x")).doubleValue();
                        }
                    }
                    assertThat(x).isGreaterThanOrEqualTo(4.3);
                    // stop and let the odometry catch up with the wheels before comparing with ground truth
                    driver.publish("velocity_command", Map.of("v", 0.0, "w", 0.0));
                    int settled = 0;
                    end = System.nanoTime() + 8_000_000_000L;
                    while (System.nanoTime() < end && settled < 5) {
                        synchronized (this) {
                            wait(100);
                        }
                        double latest = ((Number) poses.get(poses.size() - 1).data().get("x")).doubleValue();
                        settled = latest == x ? settled + 1 : 0;
                        x = latest;
                    }
                    assertThat(settled).as("odometry still changing after the stop").isEqualTo(5);
                    double trueX = simulated.simulation().call(s -> s.robot("r1").body().pose().x()).get(5, TimeUnit.SECONDS);
                    assertThat(trueX).isCloseTo(x, org.assertj.core.api.Assertions.within(0.1));
                }
            }
        }
    }
}
