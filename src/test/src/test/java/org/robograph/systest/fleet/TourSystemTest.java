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

/** {@code demo --scenario tour}: the guide robot shows every stand of the exhibition, in order, and the run ends with the tour. */
@Tag("socket")
class TourSystemTest {

    @Test
    @Timeout(value = 150, unit = TimeUnit.SECONDS)
    @SuppressWarnings("unchecked")
    void tourVisitsEveryStandInOrder(@TempDir Path dir) throws Exception {
        Path summaryFile = dir.resolve("summary.json");
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new DemoCli(out, new CountDownLatch(1))).execute("--scenario", "tour", "--headless",
                "--duration", "600", "--speed", "5", "--http-port", "0", "--status-every", "5", "--summary", summaryFile.toString());
        String output = bytes.toString(StandardCharsets.UTF_8);

        assertThat(code).as(output).isZero();
        Map<String, Object> summary = new ObjectMapper().readValue(Files.readString(summaryFile), Map.class);
        assertThat(summary.get("fleetTaskEnded")).as(output).isEqualTo(true);
        Map<String, Object> guide = ((List<Map<String, Object>>) summary.get("robots")).get(0);
        assertThat((List<String>) guide.get("visited")).as(output).containsExactly("stand_robots", "stand_drones",
                "stand_vision", "stand_speech", "stand_history", "stand_petri_nets");
    }
}
