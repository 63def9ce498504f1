package org.robograph.ide.playback;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The slider's event markers: starts, ends, refusals and log lines, one per pixel column. */
class TimelineMarkersTest {
    @TempDir
    Path tmp;

    private static final String HEADER = "<?xml version=\"1.0\" encoding=\"UTF-8\"?><dispatcher-log xmlns=\"urn:robograph:log:1\" "
            + "version=\"1\" dispatcher=\"r1/dispatch\" opened=\"2026-12-14T00:00:00Z\" part=\"1\">\n";

    private static String status(int seq, String kind, String id) {
        return "<status wall=\"w\" seq=\"" + seq + "\" time=\"" + seq + "\" kind=\"" + kind + "\" id=\"" + id
                + "\" net=\"N\" marking=\"[]\"" + (kind.equals("ended") ? " status=\"ok\"" : "") + "/>\n";
    }

    private PlaybackViewModel open(String body) throws Exception {
        Path f = tmp.resolve("m.log.xml");
        Files.writeString(f, HEADER + body);
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(f));
        return vm;
    }

    @Test
    void marksStartsEndsRefusalsAndLogLinesButNotFirings() throws Exception {
        PlaybackViewModel vm = open(status(1, "started", "a") + status(2, "fired", "a") + status(3, "fired", "a")
                + "<rejected wall=\"w\" id=\"b\" request=\"Run_Petri_Net\" from=\"x\" reason=\"no net\"/>\n"
                + status(4, "ended", "a") + "<log wall=\"w\" id=\"a\" net=\"N\">hello</log>\n");
        assertThat(vm.markers(6)).containsExactly(new TimelineMarker(0, EventKind.STARTED, 0),
                new TimelineMarker(3, EventKind.REJECTED, 3), new TimelineMarker(4, EventKind.ENDED, 4),
                new TimelineMarker(5, EventKind.LOG, 5));
    }

    @Test
    void aSharedColumnShowsTheMostTellingKind() throws Exception {
        PlaybackViewModel vm = open(status(1, "started", "a") + status(2, "ended", "a") + status(3, "fired", "b")
                + status(4, "fired", "b"));
        assertThat(vm.markers(2)).containsExactly(new TimelineMarker(0, EventKind.ENDED, 1));
        assertThat(vm.markers(0)).isEmpty();
    }

    @Test
    void jumpsFromMarkerToMarker() throws Exception {
        PlaybackViewModel vm = open(status(1, "started", "a") + status(2, "fired", "a") + status(3, "fired", "a")
                + status(4, "ended", "a"));
        assertThat(vm.nextMarker()).isTrue();
        assertThat(vm.positionProperty().get()).isEqualTo(1);
        assertThat(vm.nextMarker()).isTrue();
        assertThat(vm.positionProperty().get()).isEqualTo(4);
        assertThat(vm.instance("r1/dispatch", "a").orElseThrow().state()).isEqualTo("ended:ok");
        assertThat(vm.nextMarker()).isFalse();
        assertThat(vm.previousMarker()).isTrue();
        assertThat(vm.positionProperty().get()).isEqualTo(1);
        assertThat(vm.previousMarker()).isFalse();
    }

    @Test
    void damagedLinesFollowTheReadersRules() throws Exception {
        PlaybackViewModel vm = open(status(1, "started", "a") + "<status wall=\"w\" seq=\"2\n" + "garbage\n"
                + "<reopened wall=\"w\"/>\n" + status(3, "fired", "a") + "<status time=\"4");
        assertThat(vm.eventCount()).isEqualTo(3); // started, reopened, fired
        assertThat(vm.index().orElseThrow().truncated()).hasSize(1).allSatisfy(t -> assertThat(t).contains(":7: truncated last line"));
        assertThat(vm.index().orElseThrow().problems()).singleElement().satisfies(p -> assertThat(p).contains(":3: unreadable line"));
        assertThat(vm.statusProperty().get()).contains("1 unreadable lines skipped");
    }
}
