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
 * The main job end to end, in process (every component still a separate client over real sockets):
 * {@code demo --headless --duration 120 --speed S --summary FILE} exits 0 and its summary shows every robot
 * patrolled, the intrusion handled by the nearest idle robot and the docking preemption resumed.
 * S is 5 unless {@code -Dfleet.demo.speed=N}: the 20 starves the robots' control loops on the
 * shared 2-core machine (see the issue-7 report).
 */
@Tag("socket")
class DemoSystemTest {
    private static final String SPEED = System.getProperty("fleet.demo.speed", "5");

    @Test
    @Timeout(value = 150, unit = TimeUnit.SECONDS)
    @SuppressWarnings("unchecked")
    void surveillanceDemoPatrolsHandlesTheIntrusionAndResumesAfterDocking(@TempDir Path dir) throws Exception {
        Path summaryFile = dir.resolve("summary.json");
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new DemoCli(out, new CountDownLatch(1))).execute("--headless", "--duration", "120",
                "--speed", SPEED, "--http-port", "0", "--status-every", "5", "--summary", summaryFile.toString());
        String output = bytes.toString(StandardCharsets.UTF_8);

        assertThat(code).as(output).isZero();
        assertThat(output).contains("web        http://127.0.0.1:", "operator   name ops/", "=== summary");
        Map<String, Object> summary = new ObjectMapper().readValue(Files.readString(summaryFile), Map.class);
        assertThat((List<?>) summary.get("errors")).as(output).isEmpty();
        List<Map<String, Object>> robots = (List<Map<String, Object>>) summary.get("robots");
        assertThat(robots).extracting(r -> r.get("robot")).containsExactly("r1", "r2", "r3");
        assertThat(robots).as(output).allSatisfy(r -> assertThat((Integer) r.get("pointsVisited")).isPositive());

        List<Map<String, Object>> alarms = (List<Map<String, Object>>) summary.get("alarms");
        assertThat(alarms).as(output).isNotEmpty();
        Map<String, Object> alarm = alarms.get(0);
        assertThat(alarm.get("assigned")).as(output).isNotNull().isEqualTo(alarm.get("nearestIdle"));
        assertThat(alarm.get("doneAt")).as(output).isNotNull();

        List<Map<String, Object>> preemptions = (List<Map<String, Object>>) summary.get("preemptions");
        assertThat(preemptions).as(output)
                .anySatisfy(p -> {
                    assertThat(p.get("by")).isEqualTo("DOCK");
                    assertThat(p.get("resumedAt")).isNotNull();
                })
                .anySatisfy(p -> {
                    assertThat(p.get("by")).isEqualTo("INVESTIGATE");
                    assertThat(p.get("robot")).isEqualTo(alarm.get("assigned"));
                    assertThat(p.get("resumedAt")).isNotNull();
                });
    }
}
