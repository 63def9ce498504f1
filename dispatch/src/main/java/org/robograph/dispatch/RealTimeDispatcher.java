package org.robograph.dispatch;

import java.nio.file.Path;
import java.time.Clock;
import java.util.Optional;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import org.robograph.dispatch.bus.Bus;
import org.robograph.dispatch.engine.ExecutorScheduler;
import org.robograph.dispatch.journal.Journal;
import org.robograph.dispatch.log.LogWriter;

/**
 * A dispatcher in real time with everything around it: its loop thread, a timer thread, and optionally
 * the {@code *.log.xml} log and the recovery journal (restored on start). What {@code ./robograph
 * dispatch} runs and what a robot agent embeds. Closing stops the loop; the journal keeps the tasks.
 */
public final class RealTimeDispatcher implements AutoCloseable {
    private final DispatcherThread loop;
    private final ScheduledExecutorService timers;
    private final Dispatcher dispatcher;
    private final LogWriter log;
    private final int restored;

    private RealTimeDispatcher(Dispatcher.Config config, Bus bus, NetSource nets, Optional<Path> logFile, long logMaxBytes,
                               Optional<Path> journalDir) {
        loop = new DispatcherThread(config.name());
        timers = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "dispatch-timers-" + config.name());
            t.setDaemon(true);
            return t;
        });
        dispatcher = new Dispatcher(config, bus, Clock.systemUTC(), new ExecutorScheduler(timers, loop), loop, nets);
        log = logFile.map(f -> new LogWriter(f, config.name(), logMaxBytes, Clock.systemUTC())).orElse(null);
        if (log != null) {
            dispatcher.addListener(log);
        }
        int n = 0;
        if (journalDir.isPresent()) {
            Journal journal = new Journal(journalDir.get());
            dispatcher.addListener(journal);
            try {
                n = journal.restoreInto(dispatcher);
            } catch (RuntimeException e) {
                close();
                throw e;
            }
            timers.scheduleAtFixedRate(() -> dispatcher.execute(() -> journal.refreshTimers(dispatcher)), 1, 1,
                    TimeUnit.SECONDS);
        }
        restored = n;
    }

    /** Starts a dispatcher; with a journal folder, the tasks found there resume before this returns. */
    public static RealTimeDispatcher start(Dispatcher.Config config, Bus bus, NetSource nets, Optional<Path> logFile,
                                           long logMaxBytes, Optional<Path> journalDir) {
        return new RealTimeDispatcher(config, bus, nets, logFile, logMaxBytes, journalDir);
    }

    public Dispatcher dispatcher() {
        return dispatcher;
    }

    /** How many tasks came back from the journal. */
    public int restored() {
        return restored;
    }

    @Override
    public void close() {
        dispatcher.close();
        loop.close();
        timers.shutdownNow();
        if (log != null) {
            log.close();
        }
    }
}
