package org.robograph.sim.run;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.log.LogReader;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.nets.library.NetLibrary;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.WorldReader;

@Tag("socket")
class SimulatedRunTest {
    @Test
    void goPointOnTheSimulatedRobotEndsReachedAndWritesTheTrace() throws Exception {
        var world = new WorldReader().readResource("worlds/office.yaml");
        var library = NetLibrary.builtIn();
        StringWriter trace = new StringWriter();
        SimulatedRun.Outcome out = SimulatedRun.run(SimulatedRun.Options.in(world).at(new Pose(4, 6, 0)).speed(8).wallTimeout(60),
                library.find("GO_POINT").orElseThrow(), Map.of("x", 6.0, "y", 6.0), new LibraryNetSource(library),
                Optional.of(trace));
        assertThat(out.result()).as(out + "\n" + trace).contains("reached");
        assertThat(out.ok()).as(out.toString()).isTrue();
        assertThat(trace.toString()).contains("\"started\"").contains("\"set_goal\"").contains("\"ended\"");
    }

    @Test
    void theDispatcherLogOfASimulatedRunIsWhatTheLogReaderReads(@TempDir Path dir) throws Exception {
        var world = new WorldReader().readResource("worlds/office.yaml");
        var library = NetLibrary.builtIn();
        Path log = dir.resolve("go.log.xml");
        SimulatedRun.Outcome out = SimulatedRun.run(SimulatedRun.Options.in(world).at(new Pose(4, 6, 0)).speed(8).wallTimeout(60),
                library.find("GO_POINT").orElseThrow(), Map.of("x", 6.0, "y", 6.0), new LibraryNetSource(library),
                Optional.empty(), Optional.of(log));
        assertThat(out.ok()).as(out.toString()).isTrue();
        List<LogReader.Entry> entries = new ArrayList<>();
        LogReader.Result r = LogReader.read(log, entries::add);
        assertThat(r.damaged()).as(r.problems().toString()).isFalse();
        assertThat(r.header()).containsEntry("dispatcher", "r1/dispatch");
        assertThat(entries).anySatisfy(e -> {
            assertThat(e.element()).isEqualTo("status");
            assertThat(e.attr("kind")).contains("ended");
            assertThat(e.json("result")).contains("reached");
        });
        assertThat(entries).anySatisfy(e -> {
            assertThat(e.element()).isEqualTo("sent");
            assertThat(e.attr("type")).contains("set_goal");
        });
        assertThat(entries).anySatisfy(e -> assertThat(e.element()).isEqualTo("net"));
    }
}
