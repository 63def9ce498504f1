package org.robograph.ide.monitor;

import java.time.Duration;
import java.util.HashMap;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;
import java.util.concurrent.Executor;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.JipcException;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.client.Publication;

/**
 * Cancel and start tasks from the monitor, as far as the broker's ACL allows: requests go addressed and
 * acknowledged, so a refusal by the broker ({@code forbidden}, {@code no_receiver}) is the answer; else
 * the dispatcher's {@code Petri_Net_Accepted} / {@code Petri_Net_Rejected} (with its reason), or for a
 * cancel the task's end. State is touched only on {@code ui}.
 */
public final class OperatorActions {
    /** What became of a request: accepted or not, and the text to show. */
    public record Outcome(boolean ok, String text) {
    }

    private static final Duration ANSWER_TIMEOUT = Duration.ofSeconds(10);

    private final JipcClient client;
    private final Executor ui;
    private final Map<String, CompletableFuture<Outcome>> pending = new HashMap<>();
    /** The keys of pending cancels: only a cancel is answered by the task's end. */
    private final java.util.Set<String> cancels = new java.util.HashSet<>();
    private final AtomicLong ids = new AtomicLong();

    OperatorActions(JipcClient client, Executor ui) {
        this.client = client;
        this.ui = ui;
    }

    /** Subscribes to the dispatcher's answers (addressed to this client). */
    void listen() {
        client.subscribe(TaskRequests.ACCEPTED, m -> ui.execute(() -> onAnswer(m, true)));
        client.subscribe(TaskRequests.REJECTED, m -> ui.execute(() -> onAnswer(m, false)));
    }

    /** A fresh task id for a start without one: the answers are matched by id. */
    String newId() {
        return client.name().replace('/', '-') + "-" + System.currentTimeMillis() % 100_000 + "-" + ids.incrementAndGet();
    }

    CompletableFuture<Outcome> start(String dispatcher, Map<String, Object> run) {
        String id = String.valueOf(run.get("id"));
        return send(dispatcher, TaskRequests.RUN, run, dispatcher + " " + id, "start of " + run.get("net") + " '" + id + "'");
    }

    CompletableFuture<Outcome> cancel(String dispatcher, Map<String, Object> cancel) {
        String id = String.valueOf(cancel.get("id"));
        cancels.add(dispatcher + " " + id);
        return send(dispatcher, TaskRequests.CANCEL, cancel, dispatcher + " " + id, "cancel of '" + id + "'");
    }

    private CompletableFuture<Outcome> send(String dispatcher, String type, Map<String, Object> data, String key,
                                            String what) {
        CompletableFuture<Outcome> answer = new CompletableFuture<>();
        pending.put(key, answer);
        try {
            client.publishAcked(Publication.to(dispatcher, type, data)).whenComplete((n, err) -> {
                if (err != null) {
                    ui.execute(() -> finish(key, answer, new Outcome(false, what + " refused by the broker: " + reason(err))));
                }
            });
        } catch (RuntimeException e) {
            finish(key, answer, new Outcome(false, what + " not sent: " + reason(e)));
            return answer;
        }
        CompletableFuture.delayedExecutor(ANSWER_TIMEOUT.toMillis(), TimeUnit.MILLISECONDS, ui).execute(() ->
                finish(key, answer, new Outcome(false, what + ": no answer from " + dispatcher + " in "
                        + ANSWER_TIMEOUT.toSeconds() + " s")));
        return answer;
    }

    private static String reason(Throwable err) {
        Throwable e = err instanceof CompletionException && err.getCause() != null ? err.getCause() : err;
        return e instanceof JipcException j ? j.code() + ": " + j.getMessage() : String.valueOf(e.getMessage());
    }

    private void onAnswer(Message m, boolean accepted) {
        String key = m.from() + " " + m.data().get("id");
        String text = accepted
                ? "Accepted by " + m.from() + ": '" + m.data().get("id") + "'" + queued(m.data().get("queued"))
                : "Rejected by " + m.from() + ": " + m.data().get("reason");
        finish(key, new Outcome(accepted, text));
    }

    private static String queued(Object position) {
        return position instanceof Number n && n.intValue() > 0 ? ", queued at " + n : "";
    }

    /** A task ended: the answer to a cancel of it. */
    void onEnded(String dispatcher, String id, String status) {
        String key = dispatcher + " " + id;
        if (cancels.contains(key)) {
            finish(key, new Outcome(status.equals("cancelled"), "'" + id + "' ended: " + status));
        }
    }

    private void finish(String key, Outcome outcome) {
        cancels.remove(key);
        Optional.ofNullable(pending.remove(key)).ifPresent(f -> f.complete(outcome));
    }

    /** Only if {@code answer} is still the request waiting under {@code key} (a later one may reuse the key). */
    private void finish(String key, CompletableFuture<Outcome> answer, Outcome outcome) {
        if (pending.remove(key, answer)) {
            cancels.remove(key);
            answer.complete(outcome);
        }
    }
}
