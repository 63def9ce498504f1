package org.robograph.bench.fleet;

import com.sun.management.OperatingSystemMXBean;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadInfo;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import org.HdrHistogram.Histogram;
import org.HdrHistogram.Recorder;
import org.robograph.agent.app.Agent;
import org.robograph.agent.app.CanNodes;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.agent.nav.RobotMap;
import org.robograph.agent.nav.RobotPose;
import org.robograph.dispatch.NetSource;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.client.JipcClient;
import org.robograph.nets.model.PetriNet;
import org.robograph.sim.demo.SurveillanceScenario;
import org.robograph.sim.fleet.FleetDispatcher;
import org.robograph.sim.fleet.FleetNets;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.run.Simulation;
import org.robograph.sim.run.WorldMaps;
import org.robograph.sim.world.SimClock;
import org.robograph.sim.world.StartableWall;

/**
 * One fleet benchmark run in this process: an embedded broker on loopback, one simulation with N robots
 * in {@link BenchWorld} (each in a cell of its own) paced at {@code speed}, one agent per robot (nine
 * modules and its dispatcher, every one a JIPC client over a socket), and {@code fleet/dispatch} running
 * {@link FleetPatrolNet}, which sends each robot its PATROL and follows every robot's battery and pose. After
 * a warm-up it measures for {@code duration} wall seconds: process CPU time per wall second, messages in
 * and out of the broker (its own counters), how late the simulation's steps run (HdrHistogram of every
 * step), the simulated time achieved, patrol points reached, and CPU per thread group.
 */
public final class FleetRun {

    /** What to run: robots, simulated seconds per wall second, warm-up and measured wall seconds. */
    public record Options(int robots, double speed, double warmupSeconds, double durationSeconds) {
        public Options {
            if (robots < 1 || !(speed > 0) || warmupSeconds < 0 || !(durationSeconds > 0)) {
                throw new IllegalArgumentException("need robots >= 1, speed > 0, warm-up >= 0, duration > 0");
            }
        }
    }

    /** The measured numbers (times in seconds unless the name says otherwise). */
    public record Result(int robots, double speed, double startupSeconds, double locatedSeconds, double wallSeconds,
                         double simulatedSeconds, double cpuSeconds, int cores, int threads, long msgsIn, long msgsOut,
                         long lagMaxMicros, long lagP99Micros, long lagP50Micros, long steps, double slippedSeconds,
                         double busWaitSeconds,
                         int robotsPatrolling, long pointsReached, long drops, long slowConsumers,
                         double loadAverage, long gcCount, double gcSeconds, String gc, Map<String, Double> cpuByThread) {

        /** Cores used: process CPU seconds per wall second. */
        public double cpuCores() {
            return cpuSeconds / wallSeconds;
        }

        public double msgsInPerSecond() {
            return msgsIn / wallSeconds;
        }

        public double msgsOutPerSecond() {
            return msgsOut / wallSeconds;
        }

        public double achievedSpeed() {
            return simulatedSeconds / wallSeconds;
        }

        /** The goal: the requested pace held (1 % short at most) and every step under 50 ms late. */
        public boolean realTimeHeld() {
            return lagMaxMicros < 50_000 && achievedSpeed() >= 0.99 * speed;
        }

        public Map<String, Object> toJson() {
            Map<String, Object> m = new LinkedHashMap<>();
            m.put("robots", robots);
            m.put("speed", speed);
            m.put("startupSeconds", round(startupSeconds));
            m.put("locatedSeconds", round(locatedSeconds));
            m.put("wallSeconds", round(wallSeconds));
            m.put("simulatedSeconds", round(simulatedSeconds));
            m.put("achievedSpeed", round(achievedSpeed()));
            m.put("cpuSeconds", round(cpuSeconds));
            m.put("cpuCores", round(cpuCores()));
            m.put("cores", cores);
            m.put("cpuPercentOfMachine", round(100 * cpuCores() / cores));
            m.put("threads", threads);
            m.put("msgsIn", msgsIn);
            m.put("msgsOut", msgsOut);
            m.put("msgsInPerSecond", round(msgsInPerSecond()));
            m.put("msgsOutPerSecond", round(msgsOutPerSecond()));
            m.put("steps", steps);
            m.put("lagMaxMs", lagMaxMicros / 1000.0);
            m.put("lagP99Ms", lagP99Micros / 1000.0);
            m.put("lagP50Ms", lagP50Micros / 1000.0);
            m.put("slippedSeconds", round(slippedSeconds));
            m.put("busWaitSeconds", round(busWaitSeconds));
            m.put("realTimeHeld", realTimeHeld());
            m.put("robotsPatrolling", robotsPatrolling);
            m.put("pointsReached", pointsReached);
            m.put("brokerDrops", drops);
            m.put("brokerSlowConsumers", slowConsumers);
            m.put("loadAverage", round(loadAverage));
            m.put("gc", gc);
            m.put("gcCollections", gcCount);
            m.put("gcSeconds", round(gcSeconds));
            Map<String, Double> cpu = new LinkedHashMap<>();
            cpuByThread.forEach((k, v) -> cpu.put(k, round(v)));
            m.put("cpuSecondsByThread", cpu);
            return m;
        }

        private static double round(double v) {
            return Math.round(v * 100) / 100.0;
        }
    }

    private FleetRun() {
    }

    /** Runs the benchmark; {@code progress} gets a line now and then (start-up, measuring). */
    public static Result run(Options o, java.util.function.Consumer<String> progress) throws Exception {
        long t0 = System.nanoTime();
        SurveillanceScenario scenario = SurveillanceScenario.of(BenchWorld.cells(o.robots()), o.robots());
        PetriNet fleetNet = FleetPatrolNet.forRobots(scenario.robots());
        NetSource nets = NetSource.of(fleetNet).orElse(FleetNets.withLibrary());
        RobotMap map = WorldMaps.of(scenario.world());
        List<AutoCloseable> open = new ArrayList<>();
        ExecutorService starter = Executors.newFixedThreadPool(Math.min(4, o.robots()));
        try {
            BrokerServer broker = BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build());
            open.add(broker);
            String host = "127.0.0.1";
            int port = broker.port();
            StartableWall wall = new StartableWall();
            Simulation sim = new Simulation(scenario.world(), SimClock.paced(Simulation.epoch(), o.speed(), wall));
            open.add(0, sim);
            for (String r : scenario.robots()) {
                sim.addRobot(r, scenario.starts().get(r));
            }
            sim.connect(host, port, Optional.empty());
            List<Future<Agent>> starting = new ArrayList<>();
            for (String r : scenario.robots()) {
                Pose p = scenario.starts().get(r);
                ModuleContext ctx = new ModuleContext(r, host, port, Optional.empty(), sim.robotTime());
                starting.add(starter.submit(() -> Agent.start(new Agent.Config(ctx, CanNodes.loopback(sim.robot(r).network()),
                        map, new RobotPose(p.x(), p.y(), p.heading()), RobotGeometry.STANDARD, true, nets))));
            }
            List<Agent> agents = new ArrayList<>();
            for (Future<Agent> f : starting) {
                agents.add(f.get(120, TimeUnit.SECONDS));
                open.add(0, agents.get(agents.size() - 1));
            }
            PatrolCounter counter = PatrolCounter.start(host, port);
            open.add(0, counter);
            FleetDispatcher fleet = FleetDispatcher.start(host, port, Optional.empty(), sim.robotTime(), nets);
            open.add(0, fleet);
            double startup = (System.nanoTime() - t0) / 1e9;
            progress.accept(String.format(java.util.Locale.ROOT, "started %d agents (%d JIPC clients) in %.1f s",
                    agents.size(), broker.metrics().clients(), startup));
            Recorder lateness = new Recorder(3_600_000_000L, 3);
            AtomicLong steps = new AtomicLong();
            sim.onStepLateness(late -> {
                lateness.recordValue(Math.min(3_600_000_000L, late / 1000));
                steps.incrementAndGet();
            });
            wall.start();
            sim.start();
            for (int i = 0; i < agents.size(); i++) {
                agents.get(i).located().toCompletableFuture().get(60, TimeUnit.SECONDS);
            }
            double located = (System.nanoTime() - t0) / 1e9;
            fleet.run("bench", fleetNet.name(), "patrols", fleetArgs(scenario));
            sleepWall(o.warmupSeconds(), sim);

            OperatingSystemMXBean os = (OperatingSystemMXBean) ManagementFactory.getOperatingSystemMXBean();
            ThreadMXBean threads = ManagementFactory.getThreadMXBean();
            Map<Long, Long> threadCpu0 = threadCpu(threads);
            long cpu0 = os.getProcessCpuTime();
            long[] gc0 = gcTotals();
            Map<String, Object> m0 = broker.metrics().snapshot();
            double sim0 = sim.time();
            double slipped0 = sim.clock().slipped().toNanos() / 1e9;
            double busWait0 = sim.busWait().toNanos() / 1e9;
            long reached0 = counter.reached();
            long steps0 = steps.get();
            lateness.getIntervalHistogram();
            long w0 = System.nanoTime();
            progress.accept(String.format(java.util.Locale.ROOT, "measuring for %.0f s (%d robots at %.1fx)",
                    o.durationSeconds(), o.robots(), o.speed()));
            sleepWall(o.durationSeconds(), sim);
            long w1 = System.nanoTime();
            Histogram lag = lateness.getIntervalHistogram();
            long cpu1 = os.getProcessCpuTime();
            long[] gc1 = gcTotals();
            Map<String, Object> m1 = broker.metrics().snapshot();
            double sim1 = sim.time();
            Map<String, Double> byThread = cpuByThreadGroup(threads, threadCpu0);
            int threadCount = threads.getThreadCount();
            if (sim.failure().isPresent()) {
                throw new IllegalStateException("the simulation stopped", sim.failure().get());
            }
            return new Result(o.robots(), o.speed(), startup, located, (w1 - w0) / 1e9, sim1 - sim0, (cpu1 - cpu0) / 1e9,
                    os.getAvailableProcessors(), threadCount, delta(m0, m1, "msgsIn"), delta(m0, m1, "msgsOut"),
                    lag.getMaxValue(), lag.getValueAtPercentile(99), lag.getValueAtPercentile(50), steps.get() - steps0,
                    sim.clock().slipped().toNanos() / 1e9 - slipped0, sim.busWait().toNanos() / 1e9 - busWait0, counter.robotsReached(), counter.reached() - reached0,
                    delta(m0, m1, "drops"), delta(m0, m1, "slowConsumers"), os.getSystemLoadAverage(), gc1[0] - gc0[0],
                    (gc1[1] - gc0[1]) / 1000.0, gcNames(), byThread);
        } finally {
            starter.shutdownNow();
            for (AutoCloseable c : open) {
                try {
                    c.close();
                } catch (Exception e) {
                    progress.accept("while stopping: " + e);
                }
            }
        }
    }

    private static Map<String, Object> fleetArgs(SurveillanceScenario scenario) {
        Map<String, Object> routes = new LinkedHashMap<>();
        scenario.routes().forEach((robot, points) -> routes.put(robot, points.stream()
                .map(p -> (Object) Map.of("x", p.position().x(), "y", p.position().y())).toList()));
        Map<String, Object> args = new LinkedHashMap<>();
        args.put("routes", routes);
        args.put("lost_after", SurveillanceScenario.LOST_AFTER);
        return args;
    }

    private static void sleepWall(double seconds, Simulation sim) throws InterruptedException {
        long end = System.nanoTime() + (long) (seconds * 1e9);
        while (System.nanoTime() < end) {
            if (sim.failure().isPresent()) {
                throw new IllegalStateException("the simulation stopped", sim.failure().get());
            }
            TimeUnit.MILLISECONDS.sleep(Math.max(1, Math.min(200, (end - System.nanoTime()) / 1_000_000)));
        }
    }

    /** Collections and milliseconds spent collecting (pauses, for G1; cycles, for ZGC), summed over the collectors. */
    private static long[] gcTotals() {
        long n = 0;
        long ms = 0;
        for (java.lang.management.GarbageCollectorMXBean b : ManagementFactory.getGarbageCollectorMXBeans()) {
            n += Math.max(0, b.getCollectionCount());
            ms += Math.max(0, b.getCollectionTime());
        }
        return new long[] {n, ms};
    }

    private static String gcNames() {
        return String.join(", ", ManagementFactory.getGarbageCollectorMXBeans().stream()
                .map(java.lang.management.GarbageCollectorMXBean::getName).toList());
    }

    private static long delta(Map<String, Object> a, Map<String, Object> b, String key) {
        return ((Number) b.get(key)).longValue() - ((Number) a.get(key)).longValue();
    }

    private static Map<Long, Long> threadCpu(ThreadMXBean threads) {
        Map<Long, Long> m = new HashMap<>();
        for (long id : threads.getAllThreadIds()) {
            m.put(id, Math.max(0, threads.getThreadCpuTime(id)));
        }
        return m;
    }

    /** CPU seconds since {@code before}, by thread name with robot names and numbers folded. */
    private static Map<String, Double> cpuByThreadGroup(ThreadMXBean threads, Map<Long, Long> before) {
        Map<String, Double> groups = new HashMap<>();
        for (ThreadInfo info : threads.getThreadInfo(threads.getAllThreadIds())) {
            if (info == null) {
                continue;
            }
            long cpu = threads.getThreadCpuTime(info.getThreadId());
            if (cpu < 0) {
                continue;
            }
            double s = (cpu - before.getOrDefault(info.getThreadId(), 0L)) / 1e9;
            String group = info.getThreadName().replaceAll("r\\d+", "rN").replaceAll("\\d+", "N");
            groups.merge(group, s, Double::sum);
        }
        Map<String, Double> top = new LinkedHashMap<>();
        groups.entrySet().stream().sorted(Map.Entry.<String, Double>comparingByValue(Comparator.reverseOrder())).limit(12)
                .forEach(e -> top.put(e.getKey(), e.getValue()));
        return top;
    }

    /**
     * Counts, from every dispatcher's {@code Petri_Net_Status}, the patrol legs that ended {@code reached}
     * ({@code PATROL_GO}, the GO_POINT a PATROL runs per point) per robot. A client of its own, as the
     * demo's monitor is, so its share of the broker's traffic is part of the measurement.
     */
    private static final class PatrolCounter implements AutoCloseable {
        private final JipcClient client;
        private final Map<String, AtomicLong> byRobot = new ConcurrentHashMap<>();

        private PatrolCounter(JipcClient client) {
            this.client = client;
        }

        static PatrolCounter start(String host, int port) throws Exception {
            JipcClient c = JipcClient.builder().address(host, port).name("bench/counter").build();
            PatrolCounter p = new PatrolCounter(c);
            try {
                c.connect().get(15, TimeUnit.SECONDS);
                c.subscribe("Petri_Net_Status", "*", m -> {
                    Map<String, Object> d = m.data();
                    if ("ended".equals(d.get("kind")) && "PATROL_GO".equals(d.get("id")) && "reached".equals(d.get("result"))) {
                        String from = String.valueOf(d.get("dispatcher"));
                        String robot = from.contains("/") ? from.substring(0, from.indexOf('/')) : from;
                        p.byRobot.computeIfAbsent(robot, k -> new AtomicLong()).incrementAndGet();
                    }
                });
                CompletableFuture<?> barrier = c.catalog();
                barrier.get(15, TimeUnit.SECONDS);
                return p;
            } catch (Exception | Error e) {
                c.close();
                throw e;
            }
        }

        long reached() {
            return byRobot.values().stream().mapToLong(AtomicLong::get).sum();
        }

        int robotsReached() {
            return byRobot.size();
        }

        @Override
        public void close() {
            client.close();
        }
    }
}
