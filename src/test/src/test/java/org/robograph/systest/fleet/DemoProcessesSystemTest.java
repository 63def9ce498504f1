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
import picocli.CommandLine;

/**
 * {@code demo --processes --kill r3@10}: the broker, the simulator, each robot's agent and the fleet run as
 * separate OS processes; r3's agent process is killed with SIGKILL 10 simulated seconds in. The fleet notices
 * the silence within {@code --lost-after}, the nearest remaining robot is given r3's route, and nothing
 * else stops: every other process is alive at the end, the other robots still drive after the kill (the one
 * sent to the intrusion after the loss was noticed too), and no process is left behind. At 2x (the processes share a wall-clock based time).
 */
@Tag("socket")
class DemoProcessesSystemTest {
    private static final double LOST_AFTER = 8;
    private static final double KILL_AT = 10;

    @Test
    @Timeout(value = 120, unit = TimeUnit.SECONDS)
    @SuppressWarnings("unchecked")
    void killingOneAgentProcessReassignsItsRouteAndNothingElseStops(@TempDir Path dir) throws Exception {
        Path summaryFile = dir.resolve("summary.json");
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new DemoCli(out, new CountDownLatch(1))).execute("--processes", "--headless",
                "--duration", "36", "--speed", "2", "--http-port", "0", "--status-every", "5",
                "--lost-after", String.valueOf(LOST_AFTER), "--kill", "r3@" + KILL_AT, "--summary", summaryFile.toString());
        String output = bytes.toString(StandardCharsets.UTF_8);

        assertThat(code).as(output).isZero();
        Map<String, Object> summary = new ObjectMapper().readValue(Files.readString(summaryFile), Map.class);
        List<Map<String, Object>> processes = (List<Map<String, Object>>) summary.get("processes");
        assertThat(processes).extracting(p -> p.get("name"))
                .containsExactly("broker", "sim", "agent r1", "agent r2", "agent r3", "fleet");
        assertThat(processes).as(output).allSatisfy(p -> assertThat(p.get("aliveAtEnd"))
                .isEqualTo(!"agent r3".equals(p.get("name"))));
        for (Map<String, Object> p : processes) {
            ProcessHandle.of(((Number) p.get("pid")).longValue())
                    .ifPresent(h -> assertThat(h.isAlive()).as(p.get("name") + " after the demo").isFalse());
        }

        List<Map<String, Object>> lost = (List<Map<String, Object>>) summary.get("lost");
        assertThat(lost).as(output).singleElement().satisfies(r3 -> {
            assertThat(r3.get("robot")).isEqualTo("r3");
            assertThat(((Number) r3.get("noticedAt")).doubleValue() - KILL_AT).isBetween(LOST_AFTER - 2, LOST_AFTER + 3);
            assertThat(r3.get("takenOverBy")).isNotNull().isEqualTo(r3.get("nearestRemaining"));
            assertThat(r3.get("takenOverAt")).isNotNull();
        });
        double noticed = ((Number) lost.get(0).get("noticedAt")).doubleValue();

        // nothing else stops: the other robots still drive after the kill, the intrusion's robot after the loss too
        List<Map<String, Object>> robots = (List<Map<String, Object>>) summary.get("robots");
        assertThat(robots).filteredOn(r -> !"r3".equals(r.get("robot"))).as(output).hasSize(2)
                .allSatisfy(r -> assertThat(((Number) r.get("lastMoveAt")).doubleValue()).isGreaterThan(KILL_AT));
        List<Map<String, Object>> alarms = (List<Map<String, Object>>) summary.get("alarms");
        assertThat(alarms).as(output).isNotEmpty();
        Object investigator = alarms.get(0).get("assigned");
        assertThat(investigator).as(output).isNotNull().isNotEqualTo("r3");
        assertThat(robots).filteredOn(r -> investigator.equals(r.get("robot"))).singleElement()
                .satisfies(r -> assertThat(((Number) r.get("lastMoveAt")).doubleValue()).as(output).isGreaterThan(noticed));
    }
}
