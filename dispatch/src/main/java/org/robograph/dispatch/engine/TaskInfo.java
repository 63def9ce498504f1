package org.robograph.dispatch.engine;

import java.util.Objects;
import java.util.Optional;
import org.robograph.nets.model.RunMode;

/** Who asked for a task and how it shares the dispatcher (NET-FORMAT.md "Dispatcher messages"). */
public record TaskInfo(String owner, String requester, int priority, RunMode mode, Optional<String> parent) {
    public TaskInfo {
        Objects.requireNonNull(owner, "owner");
        Objects.requireNonNull(requester, "requester");
        Objects.requireNonNull(mode, "mode");
        Objects.requireNonNull(parent, "parent");
    }

    public static TaskInfo local(String owner) {
        return new TaskInfo(owner, owner, 0, RunMode.PARALLEL, Optional.empty());
    }
}
