package org.robograph.bench.fleet;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.nets.model.PetriNet;
import org.robograph.sim.demo.SurveillanceScenario;
import picocli.CommandLine;

/** The plumbing of {@code bench fleet}: two robots for a few seconds at 5x, and the generated world and net. */
class FleetBenchTest {

    @Test
    @Tag("socket")
    void twoRobotsPatrolAndTheNumbersAreMeasured(@TempDir Path dir) throws Exception {
        Path json = dir.resolve("fleet.json");
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
        int code = new CommandLine(new FleetBench(out)).execute("--robots", "2", "--speed", "5", "--warmup", "2",
                "--duration", "3", "--json", json.toString());
        String text = bytes.toString(StandardCharsets.UTF_8);
        assertThat(code).as(text).isZero();
        assertThat(text).contains("broker", "sim clock", "goal: real time held");
        @SuppressWarnings("unchecked")
        Map<String, Object> r = new ObjectMapper().readValue(Files.readString(json), Map.class);
        assertThat(r.get("robots")).isEqualTo(2);
        assertThat(((Number) r.get("msgsInPerSecond")).doubleValue()).as(text).isPositive();
        assertThat(((Number) r.get("msgsOutPerSecond")).doubleValue()).as(text).isPositive();
        assertThat(((Number) r.get("cpuSeconds")).doubleValue()).as(text).isPositive();
        // 3 wall s at 5x: about 15 simulated s, 100 steps per simulated s, each step's lateness recorded
        assertThat(((Number) r.get("simulatedSeconds")).doubleValue()).as(text).isGreaterThan(3);
        assertThat(((Number) r.get("steps")).longValue()).as(text).isGreaterThan(300);
        assertThat(r.get("robotsPatrolling")).as(text).isEqualTo(2);
        assertThat(((Map<?, ?>) r.get("cpuSecondsByThread")).containsKey("simulation")).as(text).isTrue();
    }

    @Test
    void everyRobotHasACellOfItsOwnWithThreePatrolPoints() {
        SurveillanceScenario s = SurveillanceScenario.of(BenchWorld.cells(5), 5);
        assertThat(s.robots()).hasSize(5);
        for (int i = 0; i < 5; i++) {
            double x0 = i * BenchWorld.CELL;
            assertThat(s.routes().get("r" + (i + 1))).hasSize(3)
                    .allSatisfy(p -> assertThat(p.position().x()).isBetween(x0, x0 + BenchWorld.CELL));
            assertThat(s.starts().get("r" + (i + 1)).x()).isBetween(x0, x0 + BenchWorld.CELL);
        }
    }

    @Test
    void fleetNetGrowsLinearlyWithTheRobots() {
        int ten = FleetPatrolNet.xml(robots(10)).length();
        int hundred = FleetPatrolNet.xml(robots(100)).length();
        assertThat(hundred).isLessThan(11 * ten);
        PetriNet net = FleetPatrolNet.forRobots(robots(50));
        assertThat(net.name()).isEqualTo(FleetPatrolNet.NAME);
    }

    private static List<String> robots(int n) {
        return java.util.stream.IntStream.rangeClosed(1, n).mapToObj(i -> "r" + i).toList();
    }
}
