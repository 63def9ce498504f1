package org.robograph.sim.run;

import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import java.util.function.LongConsumer;
import org.robograph.agent.app.RateGate;
import org.robograph.agent.app.SteppedTime;
import static org.robograph.agent.app.WireNumbers.fine;
import org.robograph.agent.can.LoopbackCanBus;
import org.robograph.jipc.client.JipcClient;
import org.robograph.sim.devices.RobotHardware;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.sensors.PersonDetector;
import org.robograph.sim.world.SimClock;
import org.robograph.sim.world.SimRobot;
import org.robograph.sim.world.SimWorld;
import org.robograph.sim.world.World;

/**
 * A running simulation: the world stepped at {@link #DT} on a {@link SimClock} (virtual, real time or
 * N times faster) by one thread, each robot's CAN devices on a loopback network of its own, and the
 * robot time ({@link SteppedTime}) that agents' timers and dispatchers run on, fired after every step.
 * Per robot, a JIPC client {@code robot/sim} publishes what the simulator knows and a robot's own
 * sensors would not tell over CAN: {@code ground_truth{x,y,theta}} and {@code people} (the person
 * detector), at 10 Hz while they change, once per {@link #TRUTH_KEEP_ALIVE} / {@link #PEOPLE_KEEP_ALIVE}
 * while they do not (a robot standing in an empty room). Anything that touches the world from another
 * thread goes through {@link #call(Function)}, which runs it between two steps. A paced loop reports how
 * late each step is ({@link #onStepLateness(LongConsumer)}).
 *
 * <p>A paced simulation faster than real time with clients does not run further ahead of the bus than the
 * robots' control loops tolerate: the first robot's {@code robot/sim} publishes the simulated time ({@code sim_clock{t}}, every
 * {@link #PROBE_PERIOD}) and reads it back through the broker; while the last one back is more than
 * {@link #MAX_AHEAD_OF_BUS} old, the loop waits (up to a wall second at a time) and its clock's schedule
 * slips by the wait ({@link #busWait()}). At 20x a broker hop of 10 ms of wall time is a fifth of a second of
 * robot time; on a busy machine hops take longer, and without this the robots would drive on poses and
 * sonar a second old (stale: stop and go) while the world moves on.
 */
public final class Simulation implements AutoCloseable {
    public static final double DT = 0.01;
    private static final Duration STEP = Duration.ofNanos(Math.round(DT * 1e9));
    private static final double PUBLISH_PERIOD = 0.1;
    /** Seconds between two {@code ground_truth} of a robot that does not move. */
    public static final double TRUTH_KEEP_ALIVE = 1.0;
    /** Simulated seconds between two {@code sim_clock} probes. */
    public static final double PROBE_PERIOD = 0.05;
    /**
     * How far (simulated seconds) the simulation may run ahead of the latest probe it has read back: a
     * pose has three broker hops behind it and a command one more, so at a tenth of a second per hop the
     * robots track their paths through a 0.7 m door as at real time; at a quarter they hit the jambs at 20x.
     */
    public static final double MAX_AHEAD_OF_BUS = 0.1;
    public static final String CLOCK_PROBE = "sim_clock";
    /** Seconds between two {@code people} that have not changed. */
    public static final double PEOPLE_KEEP_ALIVE = 0.5;

    private final SimWorld world;
    private final SimClock clock;
    private final SteppedTime time;
    private final Map<String, SimulatedRobot> robots = new LinkedHashMap<>();
    private final ConcurrentLinkedQueue<Runnable> tasks = new ConcurrentLinkedQueue<>();
    private final PersonDetector people = new PersonDetector(2 * Math.PI, 6.0);
    private final List<JipcClient> clients = new ArrayList<>();
    /** The robot/sim clients only publish (and one reads its probe back): one handler thread for all of them. */
    private final java.util.concurrent.ExecutorService clientThread = java.util.concurrent.Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "sim-clients");
        t.setDaemon(true);
        return t;
    });
    private final Map<String, RateGate<Pose>> truthGates = new LinkedHashMap<>();
    private final Map<String, RateGate<List<Map<String, Object>>>> peopleGates = new LinkedHashMap<>();
    private volatile LongConsumer stepLateness = late -> { };
    private JipcClient probe;
    private volatile double busTime = Double.NaN;
    private final Object probeLock = new Object();
    private double nextProbe;
    private volatile long busWaitNanos;
    private Thread thread;
    private volatile boolean running;
    private volatile Throwable failure;
    private double nextPublish;

    /** One simulated robot: its body, its devices and its CAN network. */
    public record SimulatedRobot(SimRobot body, RobotHardware hardware, LoopbackCanBus.Network network,
                                 Optional<JipcClient> client) {
    }

    public Simulation(World world, SimClock clock) {
        this.world = new SimWorld(world);
        this.clock = clock;
        this.time = new SteppedTime(clock.asClock());
    }

    public SimWorld world() {
        return world;
    }

    public SimClock clock() {
        return clock;
    }

    /** The robot time of this simulation, for agents and dispatchers. */
    public SteppedTime robotTime() {
        return time;
    }

    /** Adds a robot with its devices on a new loopback network. Call before {@link #start()}. */
    public SimulatedRobot addRobot(String name, Pose start) {
        SimRobot body = world.addRobot(name, start);
        LoopbackCanBus.Network network = LoopbackCanBus.network();
        // robots powered up at different moments: the k-th one's devices run 30 ms * k (mod 100 ms) behind
        // the first's, so that fifty sonar rings, odometries and poses do not all go out in the same step
        double phase = (robots.size() * 3 % 10) * DT;
        RobotHardware hw = RobotHardware.attach(world, body, network, name.hashCode(), world.time() + phase);
        SimulatedRobot r = new SimulatedRobot(body, hw, network, Optional.empty());
        robots.put(name, r);
        truthGates.put(name, new RateGate<>(0, TRUTH_KEEP_ALIVE));
        peopleGates.put(name, new RateGate<>(0, PEOPLE_KEEP_ALIVE));
        return r;
    }

    /** Connects {@code robot/sim} to the broker for every robot, defining its types. */
    public void connect(String host, int port, Optional<String> token) throws Exception {
        for (Map.Entry<String, SimulatedRobot> e : robots.entrySet()) {
            JipcClient c = JipcClient.builder().address(host, port).name(e.getKey() + "/sim").token(token.orElse(null))
                    .handlerExecutor(clientThread).build();
            c.connect().get(15, TimeUnit.SECONDS);
            c.define("ground_truth", Map.of("fields", Map.of("x", "number", "y", "number", "theta", "number"),
                    "required", List.of("x", "y", "theta")), true, "Simulator: the robot's true pose on the map (m, rad), 10 Hz while it moves, 1 Hz while it stands.");
            c.define("people", Map.of("fields", Map.of("people", "list"), "required", List.of("people")), true,
                    "Simulator person detector: [{name, kind, bearing (rad from the heading, + = left), distance (m)}], 10 Hz while it changes, 2 Hz while it does not.");
            if (probe == null) {
                c.define(CLOCK_PROBE, Map.of("fields", Map.of("t", "number"), "required", List.of("t")), true,
                        "Simulator: its simulated time (s), 20 Hz, read back by itself to know how far behind the bus is.");
                c.subscribe(CLOCK_PROBE, c.name(), true, m -> {
                    if (m.data().get("t") instanceof Number t) {
                        synchronized (probeLock) {
                            busTime = t.doubleValue();
                            probeLock.notifyAll();
                        }
                    }
                });
                probe = c;
            }
            c.catalog().get(15, TimeUnit.SECONDS);
            clients.add(c);
            SimulatedRobot r = e.getValue();
            e.setValue(new SimulatedRobot(r.body(), r.hardware(), r.network(), Optional.of(c)));
        }
    }

    public SimulatedRobot robot(String name) {
        SimulatedRobot r = robots.get(name);
        if (r == null) {
            throw new IllegalArgumentException("no simulated robot '" + name + "'");
        }
        return r;
    }

    /** Starts the stepping thread. */
    public void start() {
        running = true;
        thread = new Thread(this::loop, "simulation");
        thread.setDaemon(true);
        thread.start();
    }

    /** Steps {@code seconds} of simulated time on the caller's thread (the loop must not be running). */
    public void runFor(double seconds) throws InterruptedException {
        if (running) {
            throw new IllegalStateException("the simulation loop is running");
        }
        long n = Math.round(seconds / DT);
        for (long i = 0; i < n; i++) {
            stepOnce();
        }
    }

    private void loop() {
        try {
            while (running) {
                stepOnce();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (RuntimeException | Error e) {
            failure = e;
            running = false;
        }
    }

    private void stepOnce() throws InterruptedException {
        Runnable t;
        while ((t = tasks.poll()) != null) {
            t.run();
        }
        awaitBus();
        double now = world.time();
        for (SimulatedRobot r : robots.values()) {
            r.hardware().step(now);
        }
        world.step(DT);
        stepLateness.accept(clock.advance(STEP));
        time.runDue();
        if (probe != null && world.time() + 1e-9 >= nextProbe) {
            nextProbe = world.time() + PROBE_PERIOD;
            probe.publish(CLOCK_PROBE, Map.of("t", fine(world.time())));
        }
        if (world.time() + 1e-9 >= nextPublish) {
            nextPublish += PUBLISH_PERIOD;
            publishTruth();
        }
    }

    private void publishTruth() {
        double now = world.time();
        for (Map.Entry<String, SimulatedRobot> e : robots.entrySet()) {
            SimulatedRobot r = e.getValue();
            if (r.client().isEmpty()) {
                continue;
            }
            Pose p = r.body().pose();
            if (truthGates.get(e.getKey()).offer(p, now)) {
                Map<String, Object> truth = new LinkedHashMap<>();
                truth.put("x", fine(p.x()));
                truth.put("y", fine(p.y()));
                truth.put("theta", fine(p.heading()));
                r.client().get().publish("ground_truth", truth);
            }
            List<Map<String, Object>> seen = new ArrayList<>();
            for (PersonDetector.Detection d : people.detect(world, p)) {
                Map<String, Object> m = new LinkedHashMap<>();
                m.put("name", d.name());
                m.put("kind", d.kind().name().toLowerCase());
                m.put("bearing", fine(d.bearing()));
                m.put("distance", fine(d.distance()));
                seen.add(m);
            }
            if (peopleGates.get(e.getKey()).offer(seen, now)) {
                r.client().get().publish("people", Map.of("people", seen));
            }
        }
    }

    /**
     * Waits while the bus is more than {@link #MAX_AHEAD_OF_BUS} behind: a paced loop faster than real time,
     * with clients. At real time the world is the wall clock, as for a real robot, and a slow bus is a
     * finding of the run, not something to hide by holding the world.
     */
    private void awaitBus() throws InterruptedException {
        if (probe == null || !running || clock.isVirtual() || clock.speed() <= 1 || Double.isNaN(busTime)
                || world.time() - busTime <= MAX_AHEAD_OF_BUS) {
            return;
        }
        long start = System.nanoTime();
        long deadline = start + 1_000_000_000L;
        synchronized (probeLock) {
            long left;
            while (running && world.time() - busTime > MAX_AHEAD_OF_BUS && (left = deadline - System.nanoTime()) > 0) {
                probeLock.wait(Math.max(1, left / 1_000_000));
            }
        }
        busWaitNanos += System.nanoTime() - start;
        clock.slipToNow();
    }

    /** Wall time the loop has waited in all for the bus to catch up (part of the clock's {@code slipped()}). */
    public Duration busWait() {
        return Duration.ofNanos(busWaitNanos);
    }

    /**
     * {@code listener} gets, on the simulation thread after every paced step, how late the step was in
     * wall nanoseconds (0 when on time; see {@link SimClock#advance(Duration)}). Set it before {@link #start()}.
     */
    public void onStepLateness(LongConsumer listener) {
        this.stepLateness = java.util.Objects.requireNonNull(listener, "listener");
    }

    /** Runs {@code f} on the simulation thread between two steps (at once when the loop is not running). */
    public <T> CompletableFuture<T> call(Function<Simulation, T> f) {
        CompletableFuture<T> result = new CompletableFuture<>();
        Runnable task = () -> {
            try {
                result.complete(f.apply(this));
            } catch (RuntimeException e) {
                result.completeExceptionally(e);
            }
        };
        if (running) {
            tasks.add(task);
        } else {
            task.run();
        }
        return result;
    }

    /** Simulated seconds since the start. */
    public double time() {
        return world.time();
    }

    /** Why the loop stopped on its own, if it did. */
    public Optional<Throwable> failure() {
        return Optional.ofNullable(failure);
    }

    /** The simulated clock's epoch for a run: simulated times read as seconds since the start. */
    public static Instant epoch() {
        return Instant.EPOCH;
    }

    @Override
    public void close() {
        running = false;
        if (thread != null) {
            thread.interrupt();
            try {
                thread.join(5000);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            }
        }
        clients.forEach(JipcClient::close);
        clientThread.shutdown();
        robots.values().forEach(r -> {
            r.hardware().close();
            r.network().close();
        });
    }
}
