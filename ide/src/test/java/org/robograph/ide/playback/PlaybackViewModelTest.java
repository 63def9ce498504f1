package org.robograph.ide.playback;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Clock;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.SerialExecutor;
import org.robograph.dispatch.bus.Bus;
import org.robograph.dispatch.bus.InMemoryBus;
import org.robograph.dispatch.engine.VirtualClock;
import org.robograph.dispatch.engine.VirtualScheduler;
import org.robograph.dispatch.log.LogWriter;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;

class PlaybackViewModelTest {
    @TempDir
    Path tmp;

    /** Runs GO_POINT on a real dispatcher (in-memory bus, virtual time) writing its log; returns the log. */
    static Path recordGoPoint(Path dir, String name) {
        PetriNet goPoint = NetLibrary.builtIn().find("GO_POINT").orElseThrow();
        VirtualClock clock = new VirtualClock();
        VirtualScheduler scheduler = new VirtualScheduler(clock);
        InMemoryBus bus = new InMemoryBus();
        Dispatcher d = new Dispatcher(Dispatcher.Config.named(name + "/dispatch"), bus.client(name + "/dispatch"), clock,
                scheduler, new SerialExecutor(), n -> n.equals("GO_POINT") ? Optional.of(goPoint) : Optional.empty());
        Path file = dir.resolve(name + ".log.xml");
        LogWriter log = new LogWriter(file, name + "/dispatch", LogWriter.DEFAULT_MAX_BYTES, Clock.systemUTC());
        d.addListener(log);
        Bus module = bus.client(name + "/mod");
        module.publish(Dispatcher.RUN, Map.of("net", "GO_POINT", "id", "g1", "args", Map.of("x", 1, "y", 2)),
                Optional.of(name + "/dispatch"));
        scheduler.advanceBy(0.5);
        module.publish("navigator_plan", Map.of("ok", true), Optional.empty());
        scheduler.advanceBy(2);
        module.publish("autonomous_stopped", Map.of("reached", true), Optional.empty());
        log.close();
        return file;
    }

    private static List<String> marking(PlaybackViewModel vm, String dispatcher) {
        return vm.instance(dispatcher, "g1").map(InstanceState::marking).orElse(List.of());
    }

    @Test
    void stepsForwardAndBackwardThroughARecordedLogShowingTheMarkingAtEachStep() throws Exception {
        Path log = recordGoPoint(tmp, "r1");
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(log));
        assertThat(vm.eventCount()).isGreaterThan(3);
        assertThat(vm.instances()).isEmpty();
        // forward: record the marking after each status event
        java.util.List<List<String>> seen = new java.util.ArrayList<>();
        while (vm.stepForward()) {
            seen.add(marking(vm, "r1/dispatch"));
        }
        assertThat(seen).containsSubsequence(List.of("set_goal"), List.of("go"), List.of("end"));
        assertThat(seen.get(seen.size() - 1)).containsExactly("end");
        InstanceState last = vm.instance("r1/dispatch", "g1").orElseThrow();
        assertThat(last.state()).isEqualTo("ended:ok");
        assertThat(last.net()).isEqualTo("GO_POINT");
        assertThat(vm.net(last.hash())).map(PetriNet::name).contains("GO_POINT");
        // backward: the same markings in reverse
        for (int p = seen.size() - 1; p >= 1; p--) {
            assertThat(marking(vm, "r1/dispatch")).as("position %d", p + 1).isEqualTo(seen.get(p));
            assertThat(vm.stepBackward()).isTrue();
        }
        assertThat(vm.positionProperty().get()).isEqualTo(1);
        assertThat(vm.stepBackward()).isTrue();
        assertThat(vm.instances()).isEmpty();
        assertThat(vm.stepBackward()).isFalse();
    }

    @Test
    void theLastFiredTransitionAndTheEventDetailsFollowThePosition() throws Exception {
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(recordGoPoint(tmp, "r1")));
        int fired = -1;
        for (int e = 0; e < vm.eventCount(); e++) {
            if ("fired".equals(vm.event(e).attributes().get("kind"))) {
                fired = e;
                break;
            }
        }
        assertThat(fired).isNotNegative();
        vm.seek(fired + 1);
        LogEvent e = vm.currentEvent().orElseThrow();
        assertThat(e.element()).isEqualTo("status");
        assertThat(vm.instance("r1/dispatch", "g1").orElseThrow().lastFired()).contains(e.attributes().get("transition"));
        assertThat(e.details()).contains("marking: ").contains("transition: ");
    }

    @Test
    void twoRobotsLogsMergeOnOneTimelineWithATabPerInstance() throws Exception {
        Path a = recordGoPoint(tmp, "r1");
        Path b = recordGoPoint(tmp, "r2");
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(a, b));
        vm.seek(vm.eventCount());
        assertThat(vm.instances()).extracting(InstanceState::key).containsExactly("r1/dispatch g1", "r2/dispatch g1");
        for (int e = 1; e < vm.eventCount(); e++) {
            assertThat(vm.index().orElseThrow().time(e)).isGreaterThanOrEqualTo(vm.index().orElseThrow().time(e - 1));
        }
        // equal times: file order first
        assertThat(vm.event(0).dispatcher()).isEqualTo("r1/dispatch");
    }

    @Test
    void playsAtTenTimesThePaceOnManualTicksAndStopsAtTheEnd() throws Exception {
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(recordGoPoint(tmp, "r1")));
        vm.speedProperty().set(10);
        vm.play();
        vm.tick(0.01);
        assertThat(vm.timeProperty().get()).isLessThanOrEqualTo(0.1);
        int atStart = vm.positionProperty().get();
        vm.tick(0.1); // play clock 1.1 s: the plan arrived at 0.5 s
        assertThat(vm.positionProperty().get()).isGreaterThan(atStart);
        assertThat(marking(vm, "r1/dispatch")).contains("go");
        vm.tick(1);
        assertThat(vm.positionProperty().get()).isEqualTo(vm.eventCount());
        assertThat(vm.playingProperty().get()).isFalse();
    }

    @Test
    void seeksToATime() throws Exception {
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(recordGoPoint(tmp, "r1")));
        vm.seekTime(1.0);
        assertThat(vm.timeProperty().get()).isLessThanOrEqualTo(1.0);
        assertThat(marking(vm, "r1/dispatch")).contains("go");
        vm.seekTime(0);
        assertThat(vm.timeProperty().get()).isZero();
    }

    @Test
    void aTruncatedLastLineIsSkippedAndReported() throws Exception {
        Path log = recordGoPoint(tmp, "r1");
        Files.writeString(log, "<status wall=\"x\" seq=\"99\" ti", java.nio.file.StandardOpenOption.APPEND);
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(log));
        assertThat(vm.statusProperty().get()).contains("truncated last line");
        vm.seek(vm.eventCount());
        assertThat(vm.instance("r1/dispatch", "g1").orElseThrow().state()).isEqualTo("ended:ok");
    }
}
