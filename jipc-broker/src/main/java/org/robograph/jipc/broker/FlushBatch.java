package org.robograph.jipc.broker;

import java.util.ArrayList;
import java.util.List;

/**
 * Receivers written to during one read batch of the current event loop: flushed once at the end of the
 * batch, so that a burst of messages costs one system call per receiver instead of one per message.
 */
final class FlushBatch {
    private static final ThreadLocal<List<ClientSession>> PENDING = ThreadLocal.withInitial(ArrayList::new);

    private FlushBatch() {
    }

    static void add(ClientSession s) {
        PENDING.get().add(s);
    }

    static void flushAll() {
        List<ClientSession> list = PENDING.get();
        if (list.isEmpty()) {
            return;
        }
        for (int i = 0; i < list.size(); i++) {
            list.get(i).flushIfNeeded();
        }
        list.clear();
    }
}
