package org.robograph.sim.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

/** {@code ./robograph run NET --sim}: same trace and exit codes as the offline runner, on a simulated robot. */
@Tag("socket")
class SimRunCommandTest {
    private static final Path GO_POINT = Path.of("../nets/library/go_point.net.xml");

    @Test
    void goPointOnTheSimulatedRobotExitsZeroAndTracesTheEnd(@TempDir Path dir) throws Exception {
        Path trace = dir.resolve("trace.jsonl");
        int exit = new CommandLine(new SimRunCommand()).execute(GO_POINT.toString(), "--sim", "--world", "office",
                "--robot-at", "4,6", "--speed", "8", "--wall-timeout", "60", "--arg", "x=6", "--arg", "y=6",
                "--trace", trace.toString());
        assertThat(exit).isZero();
        assertThat(Files.readString(trace)).contains("\"kind\":\"started\"").contains("\"set_goal\"")
                .contains("\"status\":\"ok\"").contains("\"result\":\"reached\"");
    }

    @Test
    void aMissingParameterIsRejectedWithExitTwo() {
        int exit = new CommandLine(new SimRunCommand()).execute(GO_POINT.toString(), "--sim", "--robot-at", "4,6",
                "--wall-timeout", "30", "--arg", "x=6");
        assertThat(exit).isEqualTo(2);
    }

    @Test
    void anUnknownWorldIsInvalidInput() {
        int exit = new CommandLine(new SimRunCommand()).execute(GO_POINT.toString(), "--sim", "--world", "atlantis");
        assertThat(exit).isEqualTo(2);
    }

    @Test
    void withoutSimTheCommandRefusesToRun() {
        int exit = new CommandLine(new SimRunCommand()).execute(GO_POINT.toString());
        assertThat(exit).isEqualTo(2);
    }

    @Test
    void aLogOrTraceThatCannotBeWrittenIsInvalidInput(@TempDir Path dir) throws Exception {
        Path notADirectory = Files.writeString(dir.resolve("file.txt"), "x");
        int badLog = new CommandLine(new SimRunCommand()).execute(GO_POINT.toString(), "--sim", "--robot-at", "4,6",
                "--speed", "8", "--wall-timeout", "60", "--arg", "x=6", "--arg", "y=6",
                "--log", notADirectory.resolve("go.log.xml").toString());
        assertThat(badLog).isEqualTo(2);
        int badTrace = new CommandLine(new SimRunCommand()).execute(GO_POINT.toString(), "--sim", "--robot-at", "4,6",
                "--arg", "x=6", "--arg", "y=6", "--trace", notADirectory.resolve("trace.jsonl").toString());
        assertThat(badTrace).isEqualTo(2);
    }
}
