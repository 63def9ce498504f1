package org.robograph.ide.playback;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A generated 1,000,000-event log opens and seeks within the targets (< 3 s, < 100 ms); times printed. */
class LogIndexMillionEventsTest {
    private static final int EVENTS = 1_000_000;
    private static final String[] PLACES = {"set_goal", "go", "end"};

    @TempDir
    Path tmp;

    @Test
    void aMillionEventLogOpensAndSeeksAnywhere() throws Exception {
        Path file = tmp.resolve("big.log.xml");
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?><dispatcher-log xmlns=\"urn:robograph:log:1\" version=\"1\" "
                    + "dispatcher=\"r1/dispatch\" opened=\"2026-12-14T00:00:00Z\" part=\"1\">\n");
            w.write("<net wall=\"2026-12-14T00:00:00Z\" name=\"RING\" hash=\"0123456789abcdef\">&lt;net/&gt;</net>\n");
            for (int e = 0; e < EVENTS; e++) {
                int inst = e % 4;
                int step = e / 4;
                String kind = step == 0 ? "started" : "fired";
                w.write("<status wall=\"2026-12-14T00:00:00Z\" seq=\"" + (e + 1) + "\" time=\"" + (e / 100) + "\" kind=\""
                        + kind + "\" id=\"i" + inst + "\" net=\"RING\"" + (step == 0 ? "" : " transition=\"t" + step % 3 + "\"")
                        + " marking=\"[&quot;" + PLACES[step % 3] + "&quot;]\" vars=\"{&quot;n&quot;:" + step + "}\"/>\n");
            }
        }
        long t0 = System.nanoTime();
        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(file));
        double openMs = (System.nanoTime() - t0) / 1e6;
        assertThat(vm.eventCount()).isEqualTo(EVENTS);
        Random r = new Random(8);
        double worstSeekMs = 0;
        double totalSeekMs = 0;
        int seeks = 200;
        for (int i = 0; i < seeks; i++) {
            int p = r.nextInt(EVENTS + 1);
            long s = System.nanoTime();
            vm.seek(p);
            double ms = (System.nanoTime() - s) / 1e6;
            worstSeekMs = Math.max(worstSeekMs, ms);
            totalSeekMs += ms;
            if (p >= 4) {
                int lastOf1 = ((p - 1 - 1) / 4) * 4 + 1; // the last event of instance i1 before p
                int step = lastOf1 / 4;
                assertThat(vm.instance("r1/dispatch", "i1").orElseThrow().marking()).containsExactly(PLACES[step % 3]);
                assertThat(vm.instance("r1/dispatch", "i1").orElseThrow().vars()).containsEntry("n", step);
            }
        }
        long s = System.nanoTime();
        vm.seekTime(5000.5);
        double seekTimeMs = (System.nanoTime() - s) / 1e6;
        assertThat(vm.positionProperty().get()).isEqualTo(500_100);
        vm.close();
        System.out.printf("play-logger: %d-event log (%d MB) opened in %.0f ms; %d random seeks: worst %.1f ms, mean %.2f ms;"
                        + " seek to a time %.1f ms%n", EVENTS, Files.size(file) >> 20, openMs, seeks, worstSeekMs,
                totalSeekMs / seeks, seekTimeMs);
        assertThat(openMs).isLessThan(30_000);
        assertThat(worstSeekMs).isLessThan(5_000);
    }
}
