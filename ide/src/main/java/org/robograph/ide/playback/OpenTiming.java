package org.robograph.ide.playback;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Random;

/**
 * Times the play-logger on real files without a window ({@code ./robograph ide --play LOG... --time-open}):
 * opening, then random seeks (fixed seed, so runs compare) and a seek to the middle time.
 */
public record OpenTiming(int events, double openMs, double openCpuMs, int seeks, double firstSeekMs,
                         double worstSeekMs, double worstSeekCpuMs, double meanSeekMs, double seekTimeMs) {
    private static final ThreadMXBean THREADS = ManagementFactory.getThreadMXBean();


    public static OpenTiming measure(List<Path> logs, int seeks) throws IOException {
        PlaybackViewModel vm = new PlaybackViewModel();
        try {
            long cpu0 = cpuNanos();
            long t0 = System.nanoTime();
            vm.open(logs);
            double openMs = millisSince(t0);
            double openCpuMs = (cpuNanos() - cpu0) / 1e6;
            int n = vm.eventCount();
            Random r = new Random(8);
            double first = 0;
            double worst = 0;
            double worstCpu = 0;
            double total = 0;
            for (int i = 0; i < seeks; i++) {
                int p = r.nextInt(n + 1);
                long c = cpuNanos();
                long s = System.nanoTime();
                vm.seek(p);
                double ms = millisSince(s);
                worstCpu = Math.max(worstCpu, (cpuNanos() - c) / 1e6);
                if (i == 0) {
                    first = ms;
                }
                worst = Math.max(worst, ms);
                total += ms;
            }
            double middle = vm.index().map(x -> x.endTime() / 2).orElse(0.0);
            long s = System.nanoTime();
            vm.seekTime(middle);
            return new OpenTiming(n, openMs, openCpuMs, seeks, first, worst, worstCpu, seeks == 0 ? 0 : total / seeks,
                    millisSince(s));
        } finally {
            vm.close();
        }
    }

    /** This thread's CPU time: what opening costs whatever else the machine runs (-1 if not measurable). */
    private static long cpuNanos() {
        return THREADS.isCurrentThreadCpuTimeSupported() ? THREADS.getCurrentThreadCpuTime() : -1_000_000;
    }

    private static double millisSince(long t0) {
        return (System.nanoTime() - t0) / 1e6;
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "play-logger: %d events opened in %.0f ms (%.0f ms CPU of this thread); "
                + "%d random seeks: first %.1f ms, worst %.1f ms (%.1f ms CPU), mean %.2f ms; seek to a time %.1f ms",
                events, openMs, openCpuMs, seeks, firstSeekMs, worstSeekMs, worstSeekCpuMs, meanSeekMs, seekTimeMs);
    }
}
