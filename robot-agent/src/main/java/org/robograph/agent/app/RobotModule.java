package org.robograph.agent.app;

import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import org.robograph.jipc.client.JipcClient;
import org.robograph.jipc.client.Message;
import org.robograph.jipc.client.Publication;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * One functional module of a robot: its own JIPC client named {@code robot/module}, the message types
 * it publishes defined with schemas and docs, subscriptions restricted to its own robot's senders, and
 * timers on the robot's time. Everything a module does runs on its own serial lane of the agent's
 * workers ({@link AgentThreads.Lane}: message handlers, timers, CAN frames handed over with
 * {@link #execute(Runnable)}, one task at a time and in order), so module state needs no locks.
 */
public abstract class RobotModule implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(RobotModule.class);

    protected final ModuleContext context;
    private final String module;
    private final AgentThreads.Lane lane;
    private JipcClient client;
    private volatile boolean closed;

    protected RobotModule(ModuleContext context, String module) {
        this.context = context;
        this.module = module;
        this.lane = context.threads().lane(context.clientName(module));
    }

    /** The client name, {@code robot/module}. */
    public final String name() {
        return context.clientName(module);
    }

    /** Connects, defines the module's types, subscribes, starts its timers; returns once the broker has seen all of it. */
    public final void start() throws Exception {
        client = JipcClient.builder().address(context.brokerHost(), context.brokerPort()).name(name())
                .token(context.token().orElse(null)).handlerExecutor(lane).build();
        client.connect().get(15, TimeUnit.SECONDS);
        awaitOnLane(this::onStart);
        // the catalog answer comes after every frame sent before it on this connection: a barrier
        client.catalog().get(15, TimeUnit.SECONDS);
    }

    /** Defines types, subscribes and starts timers; runs on the module's lane. */
    protected abstract void onStart() throws Exception;

    /** Declares a published type: field types ({@code number}, {@code boolean}, {@code list}, ...), required fields. */
    protected final void define(String type, Map<String, String> fields, List<String> required, boolean latest, String doc) {
        client.define(type, Map.of("fields", new LinkedHashMap<>(fields), "required", List.copyOf(required)), latest, doc);
    }

    /** Subscribes to {@code type} from this robot's modules only. */
    protected final void on(String type, Consumer<Message> handler) {
        client.subscribe(type, context.ownMessages(), m -> {
            if (!closed) {
                handler.accept(m);
            }
        });
    }

    protected final void publish(String type, Map<String, ?> data) {
        if (!closed) {
            client.publish(Publication.of(type, data));
        }
    }

    protected final void publishTo(String to, String type, Map<String, ?> data) {
        if (!closed) {
            client.publish(Publication.to(to, type, data));
        }
    }

    /** Runs {@code task} on the module's lane. */
    protected final void execute(Runnable task) {
        if (!closed) {
            lane.execute(() -> {
                try {
                    task.run();
                } catch (RuntimeException e) {
                    LOG.error("{}: {}", name(), e.toString(), e);
                }
            });
        }
    }

    /**
     * Runs {@code task} on the module's lane every {@code period} of robot time. A tick that comes while
     * the previous one still waits for the lane is skipped: a late control loop runs once on fresh
     * data rather than several times in a row on the same data.
     */
    protected final RobotTime.Cancellable every(Duration period, Runnable task) {
        AtomicBoolean pending = new AtomicBoolean();
        Runnable tick = () -> {
            pending.set(false);
            task.run();
        };
        return context.time().every(period, () -> {
            if (pending.compareAndSet(false, true)) {
                execute(tick);
            }
        });
    }

    /** Runs {@code task} on the module's lane once after {@code delay} of robot time. */
    protected final RobotTime.Cancellable after(Duration delay, Runnable task) {
        return context.time().schedule(delay, () -> execute(task));
    }

    /** Robot time, seconds. */
    protected final double now() {
        return context.time().seconds();
    }

    protected final JipcClient client() {
        return client;
    }

    /** Releases what the module holds besides its client (CAN nodes). */
    protected void onClose() {
    }

    @Override
    public void close() {
        if (closed) {
            return;
        }
        closed = true;
        // the lane first: a timer tick already queued must not touch what onClose releases
        lane.close();
        try {
            onClose();
        } finally {
            if (client != null) {
                client.close();
            }
        }
    }

    /** Optional field helpers for message data. */
    protected static double number(Map<String, Object> data, String field, double fallback) {
        return data.get(field) instanceof Number n ? n.doubleValue() : fallback;
    }

    protected static Optional<String> text(Map<String, Object> data, String field) {
        return data.get(field) instanceof String s ? Optional.of(s) : Optional.empty();
    }

    /** Something to run on the lane that may throw. */
    private interface Task {
        void run() throws Exception;
    }

    /** Runs {@code task} on the module's lane and waits for it, rethrowing what it threw. */
    private void awaitOnLane(Task task) throws Exception {
        CompletableFuture<Void> f = new CompletableFuture<>();
        lane.execute(() -> {
            try {
                task.run();
                f.complete(null);
            } catch (Exception | Error e) {
                f.completeExceptionally(e);
            }
        });
        try {
            f.get(15, TimeUnit.SECONDS);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof Exception ex) {
                throw ex;
            }
            throw e;
        }
    }
}
