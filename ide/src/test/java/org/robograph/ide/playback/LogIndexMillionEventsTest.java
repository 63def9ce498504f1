package org.robograph.ide.playback;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A generated 1,000,000-event log opens and seeks to the right state anywhere; the times (goal < 3 s,
 * < 100 ms) are printed by {@link OpenTiming} and asserted only generously, as the box is shared.
 */
class LogIndexMillionEventsTest {
    private static final int EVENTS = 1_000_000;

    @TempDir
    Path tmp;

    @Test
    void aMillionEventLogOpensAndSeeksAnywhere() throws Exception {
        Path file = tmp.resolve("big.log.xml");
        GeneratedLog.write(file, EVENTS);
        OpenTiming timing = OpenTiming.measure(List.of(file), 200);
        System.out.println(timing);
        assertThat(timing.events()).isEqualTo(EVENTS);
        assertThat(timing.openMs()).isLessThan(30_000);
        assertThat(timing.worstSeekMs()).isLessThan(5_000);

        PlaybackViewModel vm = new PlaybackViewModel();
        vm.open(List.of(file));
        Random r = new Random(9);
        for (int i = 0; i < 200; i++) {
            int p = 4 + r.nextInt(EVENTS - 3);
            vm.seek(p);
            int lastOf1 = ((p - 1 - 1) / 4) * 4 + 1; // the last event of instance i1 before p
            int step = lastOf1 / 4;
            InstanceState i1 = vm.instance("r1/dispatch", "i1").orElseThrow();
            assertThat(i1.marking()).containsExactly(GeneratedLog.PLACES[step % 3]);
            assertThat(i1.vars()).containsEntry("n", step);
            assertThat(i1.lastFired()).isEqualTo(step == 0 ? java.util.Optional.empty()
                    : java.util.Optional.of("t" + step % 3));
        }
        vm.seekTime(5000.5);
        assertThat(vm.positionProperty().get()).isEqualTo(500_100);
        vm.close();
    }
}
