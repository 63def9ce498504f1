package org.robograph.systest.fleet;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.sim.cli.DemoCli;
import org.robograph.sim.demo.SurveillanceScenario;
import picocli.CommandLine;

/**
 * {@code demo --kill r3@30 --revive r3@75}: the fleet notices the silent robot within its timeout and gives its
 * route to the nearest remaining robot; the rest goes on; once r3's agent runs again, r3 is reinstated: the heir
 * gives the route back and r3's own patrol starts again.
 */
@Tag("socket")
class RobotLossSystemTest {

    @Test
    @Timeout(value = 150, unit = TimeUnit.SECONDS)
    @SuppressWarnings("unchecked")
    void aKilledAgentsRouteIsTakenOverAndTheOthersCarryOn(@TempDir Path dir) throws Exception {
        Path summaryFile = dir.resolve("summary.json");
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new DemoCli(out, new CountDownLatch(1))).execute("--headless", "--duration", "120",
                "--speed", "5", "--http-port", "0", "--status-every", "5", "--kill", "r3@30", "--revive", "r3@75", "--summary", summaryFile.toString());
        String output = bytes.toString(StandardCharsets.UTF_8);

        assertThat(code).as(output).isZero();
        Map<String, Object> summary = new ObjectMapper().readValue(Files.readString(summaryFile), Map.class);
        List<Map<String, Object>> lost = (List<Map<String, Object>>) summary.get("lost");
        assertThat(lost).as(output).hasSize(1);
        Map<String, Object> r3 = lost.get(0);
        assertThat(r3.get("robot")).isEqualTo("r3");
        assertThat(((Number) r3.get("noticedAt")).doubleValue() - ((Number) r3.get("killedAt")).doubleValue()).as(output)
                .isBetween(SurveillanceScenario.LOST_AFTER - 2, SurveillanceScenario.LOST_AFTER + 5);
        assertThat(r3.get("takenOverBy")).as(output).isEqualTo(r3.get("nearestRemaining")).isNotNull();
        Map<String, Object> r2 = ((List<Map<String, Object>>) summary.get("robots")).get(1);
        assertThat((Integer) r2.get("pointsVisited")).as(output).isPositive();
        assertThat(r3.get("backAt")).as(output).isNotNull();
        assertThat(((Number) r3.get("backAt")).doubleValue()).as(output).isGreaterThanOrEqualTo(75);
        assertThat(r3.get("routeGivenBackBy")).as(output).isEqualTo(r3.get("takenOverBy"));
        assertThat(r3.get("ownPatrolRestartedAt")).as(output).isNotNull();
        assertThat(r3.get("reinstatedAt")).as(output).isNotNull();
    }
}
