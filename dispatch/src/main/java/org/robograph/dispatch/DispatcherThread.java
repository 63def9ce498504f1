package org.robograph.dispatch;

import java.util.concurrent.BlockingQueue;
import java.util.concurrent.Executor;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/** The one thread that runs a dispatcher in real time: takes tasks from a queue, in order. */
public final class DispatcherThread implements Executor, AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(DispatcherThread.class);
    private final BlockingQueue<Runnable> inbox = new LinkedBlockingQueue<>();
    private final Thread thread;
    private volatile boolean stopped;

    public DispatcherThread(String name) {
        thread = new Thread(this::loop, "dispatch-" + name);
        thread.setDaemon(true);
        thread.start();
    }

    @Override
    public void execute(Runnable task) {
        if (stopped) {
            throw new java.util.concurrent.RejectedExecutionException("dispatcher loop stopped");
        }
        inbox.add(task);
    }

    public boolean isLoopThread() {
        return Thread.currentThread() == thread;
    }

    private void loop() {
        while (!stopped) {
            Runnable r;
            try {
                r = inbox.poll(100, TimeUnit.MILLISECONDS);
            } catch (InterruptedException e) {
                return;
            }
            if (r == null) {
                continue;
            }
            try {
                r.run();
            } catch (RuntimeException e) {
                LOG.error("dispatcher task failed", e);
            }
        }
    }

    @Override
    public void close() {
        stopped = true;
        thread.interrupt();
        try {
            thread.join(2000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
