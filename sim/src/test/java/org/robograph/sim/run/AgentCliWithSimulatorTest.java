package org.robograph.sim.run;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.agent.cli.AgentCli;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.protocol.ServerFrame;
import picocli.CommandLine;

/** {@code agent --sim office}: every module connects as r1/..., and the broker's catalog describes the robot. */
@Tag("socket")
class AgentCliWithSimulatorTest {

    @Test
    void everyModuleConnectsAndDefinesItsTypesWithDocs() throws Exception {
        try (BrokerServer broker = BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build())) {
            AgentCli cli = new AgentCli();
            new CommandLine(cli).parseArgs("--robot", "r1", "--broker", "127.0.0.1:" + broker.port(), "--sim", "office",
                    "--speed", "4");
            try (AgentCli.Running running = cli.start();
                 JipcClient probe = JipcClient.builder().address("127.0.0.1", broker.port()).name("test/probe").build()) {
                probe.connect().get(10, TimeUnit.SECONDS);
                assertThat(broker.clientNames()).contains("r1/base", "r1/sonar", "r1/head", "r1/battery", "r1/localize",
                        "r1/navigator", "r1/follow_path", "r1/speech", "r1/face", "r1/dispatch", "r1/sim");
                List<ServerFrame.CatalogEntry> catalog = probe.catalog().get(10, TimeUnit.SECONDS);
                for (String type : List.of("odometry", "sonar", "battery", "head_position", "hardware_fault", "robot_pose",
                        "navigator_plan", "velocity_command", "autonomous_stopped", "say_done", "face_done", "head_command")) {
                    assertThat(catalog).as(type).anySatisfy(e -> {
                        assertThat(e.type()).isEqualTo(type);
                        assertThat(e.doc()).isNotBlank();
                    });
                }
            }
        }
    }

    @Test
    void simWithAnotherBusIsRefusedWithTheReason() {
        AgentCli cli = new AgentCli();
        new CommandLine(cli).parseArgs("--robot", "r1", "--broker", "127.0.0.1:1", "--sim", "office", "--can", "socketcan:can0");
        assertThatThrownBy(cli::start).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("loopback");
    }
}
