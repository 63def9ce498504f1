package org.robograph.bench.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** The plumbing of {@code bench analysis}: the quick models with two threads, their known state counts and rates. */
class AnalysisBenchTest {

    @Test
    void theQuickRunMeasuresEveryModelWithItsKnownStateCount(@TempDir Path dir) throws Exception {
        Path json = dir.resolve("analysis.json");
        int code = new CommandLine(new AnalysisBench()).execute("--quick", "--runs", "1", "--threads", "2",
                "--json", json.toString());
        assertThat(code).isZero();
        JsonNode rows = new ObjectMapper().readTree(json.toFile()).get("rows");
        Map<String, Long> states = new HashMap<>();
        for (JsonNode r : rows) {
            states.put(r.get("model").asText(), r.get("states").asLong());
            assertThat(r.get("complete").asBoolean()).as(r.toString()).isTrue();
            assertThat(r.get("threads").asInt()).isEqualTo(2);
            assertThat(r.get("statesPerSecond").asDouble()).as(r.toString()).isPositive();
            assertThat(r.get("firstStatesPerSecond").asDouble()).as(r.toString()).isPositive();
        }
        // closed forms: philosophers 3^n, token ring n * 2^n
        assertThat(states).containsEntry("philosophers_5", 243L).containsEntry("philosophers_8", 6561L)
                .containsEntry("token_ring_8", 2048L).containsEntry("token_ring_12", 49152L);
    }
}
