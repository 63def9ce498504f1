package org.robograph.ide.app;

import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.Optional;

/** What the command line asked for: a net to open, a broker to monitor, logs to play, a catalog file. */
public record StartOptions(Optional<Path> file, Optional<String> monitor, List<Path> logs, Optional<Path> catalog) {
    public StartOptions {
        Objects.requireNonNull(file, "file");
        Objects.requireNonNull(monitor, "monitor");
        logs = List.copyOf(logs);
        Objects.requireNonNull(catalog, "catalog");
    }

    public static StartOptions none() {
        return new StartOptions(Optional.empty(), Optional.empty(), List.of(), Optional.empty());
    }

    /** The mode to open first: the monitor or play-logger when asked for, else the editor. */
    public Mode initialMode() {
        if (monitor.isPresent()) {
            return Mode.MONITOR;
        }
        return logs.isEmpty() ? Mode.EDITOR : Mode.PLAY_LOGGER;
    }
}
