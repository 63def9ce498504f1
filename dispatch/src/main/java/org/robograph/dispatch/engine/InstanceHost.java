package org.robograph.dispatch.engine;

import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * What an instance asks of its dispatcher. Calls happen on the dispatcher thread during a step; requests
 * for the dispatcher itself (runs, cancels) must be handled after the step, never re-entrantly.
 */
public interface InstanceHost {
    /** Seconds on the dispatcher clock. */
    double now();

    Map<String, Object> globals();

    /** Schedules {@code onDue} on the dispatcher thread after {@code delayNanos}. */
    Scheduler.Cancellable schedule(long delayNanos, Runnable onDue);

    /** Delivers an expiry of {@code instance}'s timer; {@code token} tells a stale expiry from the current one. */
    void timerDue(NetInstance instance, String name, Object token);

    void publish(NetInstance instance, String type, Map<String, Object> data, Optional<String> to);

    /** A {@code <run>} action: a child request when {@code to} is empty, else a request to another dispatcher. */
    void run(NetInstance instance, String net, Optional<String> id, Optional<String> to, org.robograph.nets.model.RunMode mode,
             int priority, Map<String, Object> args);

    void cancel(NetInstance instance, String id);

    void log(NetInstance instance, String text);

    /** The instance changed: {@code started}, {@code fired} (with the transition index) or {@code resumed}. */
    void changed(NetInstance instance, StatusKind kind, int transition);

    /** Entry-action re-runs of a resumed instance may re-request a running child; the host tells. */
    default List<String> childIds(NetInstance instance) {
        return List.of();
    }
}
