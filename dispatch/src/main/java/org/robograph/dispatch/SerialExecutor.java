package org.robograph.dispatch;

import java.util.ArrayDeque;
import java.util.concurrent.Executor;

/**
 * A loop without a thread, for virtual time: tasks run on the calling thread, one at a time; a task
 * submitted while another runs waits for it (no re-entrance). Not thread-safe.
 */
public final class SerialExecutor implements Executor {
    private final ArrayDeque<Runnable> tasks = new ArrayDeque<>();
    private boolean running;

    @Override
    public void execute(Runnable task) {
        tasks.add(task);
        if (running) {
            return;
        }
        running = true;
        try {
            Runnable r;
            while ((r = tasks.poll()) != null) {
                r.run();
            }
        } finally {
            running = false;
        }
    }
}
