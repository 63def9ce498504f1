package org.robograph.sim.run;

import java.io.Writer;
import java.nio.file.Path;
import java.time.Clock;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.TimeoutException;
import org.robograph.dispatch.DispatcherListener;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.dispatch.NetSource;
import org.robograph.dispatch.StatusEvent;
import org.robograph.dispatch.engine.StatusKind;
import org.robograph.dispatch.log.LogWriter;
import org.robograph.dispatch.runner.TraceWriter;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.nets.model.PetriNet;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.World;

/**
 * {@code ./robograph run NET --sim [--world W] [--robot-at X,Y] [--speed N]}: runs one net on one
 * simulated robot through the real stack, with an embedded broker on an ephemeral loopback port, and
 * writes the same JSON-lines trace as the offline runner ({@link TraceWriter}). The dispatch CLI calls
 * {@link #run(Options, PetriNet, Map, NetSource, Optional)}; the task is a parallel task of priority 0
 * with id {@code main} and owner {@code local}, as in the offline runner.
 */
public final class SimulatedRun {
    public static final String TOP_ID = "main";
    public static final String OWNER = "local";

    private SimulatedRun() {
    }

    /**
     * Where and how fast: the world, the robot's name and start pose, simulated seconds per wall second,
     * localisation corrected from ground truth, and a wall-clock limit for the whole run.
     */
    public record Options(World world, String robot, Pose start, double speed, boolean groundTruth, double wallTimeoutSeconds) {
        public Options {
            Objects.requireNonNull(world, "world");
            Objects.requireNonNull(robot, "robot");
            Objects.requireNonNull(start, "start");
            if (!(speed > 0)) {
                throw new IllegalArgumentException("speed must be positive, got " + speed);
            }
        }

        /** Robot r1 at the world's dock (or (1, 1) without one), 10 times real time, ten minutes of wall time at most. */
        public static Options in(World world) {
            Pose at = world.points(org.robograph.sim.world.NamedPoint.Kind.DOCK).stream().findFirst()
                    .map(p -> new Pose(p.position().x(), p.position().y(), p.heading())).orElse(new Pose(1, 1, 0));
            return new Options(world, "r1", at, 10, false, 600);
        }

        public Options at(Pose p) {
            return new Options(world, robot, p, speed, groundTruth, wallTimeoutSeconds);
        }

        public Options wallTimeout(double seconds) {
            return new Options(world, robot, start, speed, groundTruth, seconds);
        }

        public Options speed(double s) {
            return new Options(world, robot, start, s, groundTruth, wallTimeoutSeconds);
        }
    }

    /** How the run ended: the top task's End status, result and error, or empty when it timed out. */
    public record Outcome(Optional<String> status, Optional<Object> result, Optional<String> error, double simulatedSeconds) {
        public boolean ok() {
            return status.filter("ok"::equals).isPresent();
        }
    }

    /** Runs {@code net} with {@code args}; sub-nets come from {@code library}; the trace goes to {@code trace}. */
    public static Outcome run(Options options, PetriNet net, Map<String, Object> args, NetSource library,
                              Optional<Writer> trace) throws Exception {
        return run(options, net, args, library, trace, Optional.empty());
    }

    /**
     * {@link #run(Options, PetriNet, Map, NetSource, Optional)}, and the robot dispatcher's {@code *.log.xml}
     * (as {@code ./robograph dispatch --log} writes it, times in simulated time) into {@code log}: what
     * {@code ./robograph log} and the IDE's play-logger read.
     */
    public static Outcome run(Options options, PetriNet net, Map<String, Object> args, NetSource library,
                              Optional<Writer> trace, Optional<Path> log) throws Exception {
        NetSource nets = ((NetSource) name -> name.equals(net.name()) ? Optional.of(net) : Optional.empty()).orElse(library);
        try (BrokerServer broker = BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build());
             SimulatedSystem system = SimulatedSystem.start(options.world(), options.robot(), options.start(),
                     options.speed(), options.groundTruth(), nets, "127.0.0.1", broker.port(), Optional.empty())) {
            var dispatcher = system.agent().dispatcher();
            try {
                system.agent().located().toCompletableFuture().get((long) (options.wallTimeoutSeconds() * 1000), TimeUnit.MILLISECONDS);
            } catch (TimeoutException e) {
                return new Outcome(Optional.empty(), Optional.empty(),
                        Optional.of("the robot published no robot_pose within " + options.wallTimeoutSeconds() + " s of wall time"),
                        system.simulation().time());
            }
            CompletableFuture<Outcome> done = new CompletableFuture<>();
            Optional<LogWriter> logWriter = log.map(f -> new LogWriter(f, dispatcher.name(),
                    LogWriter.DEFAULT_MAX_BYTES, Clock.systemUTC()));
            dispatcher.execute(() -> {
                trace.ifPresent(w -> dispatcher.addListener(new TraceWriter(w, dispatcher)));
                logWriter.ifPresent(dispatcher::addListener);
                dispatcher.addListener(new DispatcherListener() {
                    @Override
                    public void onStatus(StatusEvent e, NetInstance instance) {
                        if (e.kind() == StatusKind.ENDED && e.id().equals(TOP_ID)) {
                            done.complete(new Outcome(e.status(), e.result(), e.error(), e.time()));
                        }
                    }

                    @Override
                    public void onRejected(String id, String reason, org.robograph.dispatch.bus.BusMessage request) {
                        if (id.equals(TOP_ID)) {
                            done.complete(new Outcome(Optional.of("rejected"), Optional.empty(), Optional.of(reason), 0));
                        }
                    }
                });
            });
            Map<String, Object> request = new LinkedHashMap<>();
            request.put("net", net.name());
            request.put("id", TOP_ID);
            request.put("owner", OWNER);
            request.put("priority", 0);
            request.put("mode", "parallel");
            request.put("args", args);
            dispatcher.request(OWNER, request);
            try {
                Outcome outcome = done.get((long) (options.wallTimeoutSeconds() * 1000), TimeUnit.MILLISECONDS);
                // the end is seen mid-step: let the loop finish that step (its last publishes) before closing
                CompletableFuture<Void> stepDone = new CompletableFuture<>();
                dispatcher.execute(() -> stepDone.complete(null));
                stepDone.get(10, TimeUnit.SECONDS);
                return outcome;
            } catch (TimeoutException e) {
                return new Outcome(Optional.empty(), Optional.empty(),
                        Optional.of("no end within " + options.wallTimeoutSeconds() + " s of wall time"),
                        system.simulation().time());
            } finally {
                closeOnLoop(dispatcher, logWriter);
                trace.ifPresent(w -> {
                    try {
                        w.flush();
                    } catch (java.io.IOException ignored) {
                        // the caller's writer; nothing more to do
                    }
                });
            }
        }
    }

    /** Closes the log on the dispatcher's loop, which writes it, once the steps before have run. */
    private static void closeOnLoop(org.robograph.dispatch.Dispatcher dispatcher, Optional<LogWriter> log)
            throws Exception {
        if (log.isEmpty()) {
            return;
        }
        CompletableFuture<Void> closed = new CompletableFuture<>();
        dispatcher.execute(() -> {
            try {
                dispatcher.removeListener(log.get());
                log.get().close();
                closed.complete(null);
            } catch (Exception | Error e) {
                closed.completeExceptionally(e);
            }
        });
        closed.get(10, TimeUnit.SECONDS);
    }
}
