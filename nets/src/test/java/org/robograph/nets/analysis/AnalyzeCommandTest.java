package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.nets.cli.NetsCli;
import picocli.CommandLine;

/** {@code analyze} and {@code convert} through the nets command line: output, JSON keys, exit codes. */
class AnalyzeCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cli = NetsCli.commandLine();
        cli.setOut(new PrintWriter(out));
        cli.setErr(new PrintWriter(err));
        return cli.execute(args);
    }

    private static Path sample(String model) {
        return PnmlSamples.folder().resolve(model).resolve("model.pnml");
    }

    @Test
    void jsonReportHasTheDocumentedKeysAndExitZeroWithoutProblems() throws Exception {
        assertThat(run("analyze", sample("ERK-PT-000001").toString(), "--json")).isEqualTo(0);
        JsonNode json = new ObjectMapper().readTree(out.toString());
        for (String key : new String[] {"states", "edges", "complete", "bounded", "safe", "deadlocks", "quasi_live",
            "dead_transitions", "proper_ending_always_reachable", "live", "p_invariants", "t_invariants"}) {
            assertThat(json.has(key)).as(key).isTrue();
        }
        assertThat(json.get("states").asLong()).isEqualTo(13);
        assertThat(json.get("edges").asLong()).isEqualTo(30);
        assertThat(json.get("semantics").asText()).isEqualTo("pt");
        assertThat(json.get("abstraction").asText()).contains("nondeterministic");
    }

    @Test
    void aDeadlockIsAProblemWithItsFiringSequence() {
        assertThat(run("analyze", sample("Philosophers-PT-000005").toString())).isEqualTo(1);
        assertThat(out.toString()).contains("deadlock {", "after FF1", "states 243, edges 945, complete",
                "guards and triggers");
    }

    @Test
    void incompleteExplorationSaysSo() {
        run("analyze", sample("TokenRing-PT-005").toString(), "--max-states", "10");
        assertThat(out.toString()).contains("INCOMPLETE: max-states (10) reached", "live: unknown");
    }

    @Test
    void invalidInputExitsTwo(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("bad.pnml");
        Files.writeString(bad, "<pnml><net");
        assertThat(run("analyze", bad.toString())).isEqualTo(2);
        assertThat(run("analyze", dir.resolve("missing.net.xml").toString())).isEqualTo(2);
        assertThat(run("analyze", sample("ERK-PT-000001").toString(), "--max-memory", "lots")).isEqualTo(2);
        assertThat(run("analyze", sample("ERK-PT-000001").toString(), "--threads", "0")).isEqualTo(2);
        assertThat(err.toString()).contains("--threads must be at least 1, not 0");
    }

    @Test
    void theThreadCountChangesNothingButTheCostInTheReport() throws Exception {
        assertThat(run("analyze", sample("Philosophers-PT-000005").toString(), "--json", "--threads", "1")).isEqualTo(1);
        JsonNode one = withoutCosts(out.toString());
        out.getBuffer().setLength(0);
        assertThat(run("analyze", sample("Philosophers-PT-000005").toString(), "--json", "--threads", "3")).isEqualTo(1);
        assertThat(withoutCosts(out.toString())).isEqualTo(one);
        assertThat(one.get("states").asLong()).isEqualTo(243);
    }

    private static JsonNode withoutCosts(String json) throws Exception {
        var tree = (com.fasterxml.jackson.databind.node.ObjectNode) new ObjectMapper().readTree(json);
        assertThat(tree.has("seconds")).isTrue();
        tree.remove(java.util.List.of("seconds", "cpu_seconds", "memory_bytes"));
        return tree;
    }

    @Test
    void binarySemanticsOfAPnmlNetUsesTheTaskEndingRule() {
        // no final places: a task net ends when nothing is marked, which ERK never reaches
        assertThat(run("analyze", sample("ERK-PT-000001").toString(), "--semantics", "binary")).isEqualTo(1);
        assertThat(out.toString()).contains("binary semantics", "states 13,", "proper ending always reachable: NO");
    }

    @Test
    void convertGoesFromPnmlToNetXmlAndBack(@TempDir Path dir) throws Exception {
        Path xml = dir.resolve("erk.net.xml");
        Path pnml = dir.resolve("erk.pnml");
        assertThat(run("convert", sample("ERK-PT-000001").toString(), xml.toString())).as(err.toString()).isEqualTo(0);
        assertThat(run("convert", xml.toString(), pnml.toString())).as(err.toString()).isEqualTo(0);
        out.getBuffer().setLength(0);
        assertThat(run("analyze", pnml.toString(), "--json")).isEqualTo(1);
        JsonNode json = new ObjectMapper().readTree(out.toString());
        assertThat(json.get("states").asLong()).isEqualTo(13);
    }
}
