package org.robograph.ide.monitor;

import java.util.List;

/** A dispatcher's serial slot as its last snapshot gave it: the running serial task, suspended, queued. */
public record DispatcherQueue(String dispatcher, String serial, List<String> suspended, List<String> queued, long seq) {
    public DispatcherQueue {
        suspended = List.copyOf(suspended);
        queued = List.copyOf(queued);
    }
}
