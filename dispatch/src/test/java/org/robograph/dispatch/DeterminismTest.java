package org.robograph.dispatch;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.StringWriter;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.robograph.dispatch.runner.EventsFile;
import org.robograph.dispatch.runner.OfflineRunner;
import org.robograph.nets.library.NetLibrary;

/** The same events on the same clock give the same trace, line for line. */
class DeterminismTest {
    private static String trace() {
        NetLibrary lib = NetLibrary.builtIn();
        List<EventsFile.Line> events = List.of(
                new EventsFile.Line(1, 1, "navigator_plan", "r1/nav", Optional.empty(), Map.of("ok", true)),
                new EventsFile.Line(2, 5, "autonomous_stopped", "r1/nav", Optional.empty(), Map.of("reached", true)),
                new EventsFile.Line(3, 6, "say_done", "r1/speech", Optional.empty(), Map.of()),
                new EventsFile.Line(4, 6, "face_done", "r1/head", Optional.empty(), Map.of()));
        StringWriter w = new StringWriter();
        OfflineRunner.Outcome o = new OfflineRunner(lib.find("SHOW_POINT").orElseThrow(), Map.of("x", 1, "y", 2),
                new LibraryNetSource(lib), events, Optional.empty(), "*").run(Optional.of(w));
        assertThat(o.ok()).isTrue();
        return w.toString();
    }

    @Test
    void sameEventsGiveTheSameTrace() {
        String first = trace();
        assertThat(first.lines()).hasSizeGreaterThan(10);
        assertThat(trace()).isEqualTo(first);
    }

    @Test
    void parentStartsBeforeItsChildAndChildEndsBeforeTheParentReacts() {
        List<String> lines = trace().lines().toList();
        int parent = indexOf(lines, "\"kind\":\"started\",\"id\":\"main\"");
        int child = indexOf(lines, "\"kind\":\"started\",\"id\":\"PN1\"");
        int childEnd = indexOf(lines, "\"kind\":\"ended\",\"id\":\"PN1\"");
        int parentFires = indexOf(lines, "\"transition\":\"ok\"");
        assertThat(parent).isLessThan(child);
        assertThat(childEnd).isLessThan(parentFires);
        assertThat(lines.get(childEnd)).startsWith("{\"t\":5,");
        assertThat(lines.get(parentFires)).startsWith("{\"t\":5,");
    }

    private static int indexOf(List<String> lines, String part) {
        for (int i = 0; i < lines.size(); i++) {
            if (lines.get(i).contains(part)) {
                return i;
            }
        }
        throw new AssertionError("no line with " + part + " in\n" + String.join("\n", lines));
    }
}
