package org.robograph.sim.demo;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintStream;
import java.io.Writer;
import java.net.InetAddress;
import java.net.ServerSocket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.robograph.jipc.client.JipcClient;
import org.robograph.nets.model.PetriNet;
import org.robograph.sim.run.Simulation;

/**
 * {@code demo --processes}: the demo's components as separate OS processes, started with this JVM's java and
 * class path ({@code org.robograph.sim.cli.DemoPartCli}): the broker with its web gateway (the stock broker
 * CLI, generated ACL file), the simulator (every robot's CAN bus over socketcand), one agent per robot and the
 * fleet (dispatcher and intrusion detector). This process keeps the monitor, prints the status and writes the
 * summary. Tokens are written to argument files readable by the user only (picocli {@code @FILE}), so they do
 * not show in the process list. The processes share the simulated time through {@link SharedTime}. Every child
 * ends with this run (standard input closed, then SIGTERM, then SIGKILL), on Ctrl-C too, and a child whose
 * parent died ends when its standard input does. {@code --kill ROBOT@T} kills that robot's agent process
 * with SIGKILL.
 */
final class DemoProcesses {
    private static final String PART = "org.robograph.sim.cli.DemoPartCli";
    private static final long READY_SECONDS = 60;

    private final Demo.Options options;
    private final PrintStream out;
    private final List<Child> children = new ArrayList<>();

    DemoProcesses(Demo.Options options, PrintStream out) {
        this.options = options;
        this.out = out;
    }

    /** One started part: its process, the lines of its standard output, its standard input. */
    private static final class Child {
        final String name;
        final Process process;
        final Writer stdin;
        final BlockingQueue<String> lines = new LinkedBlockingQueue<>();
        final Path errors;
        volatile boolean killed;

        Child(String name, Process process, Path errors) {
            this.name = name;
            this.process = process;
            this.errors = errors;
            this.stdin = new java.io.OutputStreamWriter(process.getOutputStream(), StandardCharsets.UTF_8);
            Thread t = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8))) {
                    for (String line; (line = r.readLine()) != null; ) {
                        lines.add(line);
                    }
                } catch (IOException e) {
                    // the process ended
                }
            }, "demo-child-" + name);
            t.setDaemon(true);
            t.start();
        }

        /** The first line starting with {@code prefix}, skipping others; fails when the child ends or is slow. */
        String await(String prefix) throws InterruptedException {
            long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(READY_SECONDS);
            while (System.nanoTime() < deadline) {
                String line = lines.poll(100, TimeUnit.MILLISECONDS);
                if (line != null && line.startsWith(prefix)) {
                    return line;
                }
                if (line == null && !process.isAlive() && lines.isEmpty()) {
                    throw new IllegalStateException(name + " exited with " + process.exitValue() + " before '" + prefix
                            + "'" + errorTail());
                }
            }
            throw new IllegalStateException(name + " printed no '" + prefix + "' within " + READY_SECONDS + " s" + errorTail());
        }

        void send(String line) {
            try {
                stdin.write(line + "\n");
                stdin.flush();
            } catch (IOException e) {
                // a child that is gone is noticed by its exit
            }
        }

        String errorTail() {
            try {
                List<String> l = Files.readAllLines(errors);
                return l.isEmpty() ? "" : "; its standard error ends: " + String.join(" | ", l.subList(Math.max(0, l.size() - 5), l.size()));
            } catch (IOException e) {
                return "";
            }
        }
    }

    Map<String, Object> run(CountDownLatch stop) throws Exception {
        long wallStart = System.nanoTime();
        Scenario scenario = Demo.scenario(options.scenario(), options.robots(), options.lostAfter());
        DemoAcl acl = DemoAcl.generate(scenario.robots());
        Path dir = Files.createTempDirectory("robograph-demo", PosixFilePermissions.asFileAttribute(PosixFilePermissions.fromString("rwx------")));
        PetriNet fleetNet = scenario.fleetNet();
        Path netsDir = Demo.writeNets(dir, fleetNet);
        Path aclFile = secret(dir.resolve("acl.yaml"), acl.yaml());
        Path robotArgs = secret(dir.resolve("robot.args"), "--token\n" + acl.robotToken() + "\n");
        Path fleetArgs = secret(dir.resolve("fleet.args"), "--token\n" + acl.fleetToken() + "\n");
        SharedTime time = new SharedTime(options.speed(), Simulation.epoch());
        Demo demo = new Demo(options, out);
        FleetMonitor monitor = null;
        Map<String, Object> summary;
        Map<String, Double> startup = new LinkedHashMap<>();
        try {
            List<String> brokerArgs = new ArrayList<>(List.of("broker", "--port", String.valueOf(options.brokerPort()),
                    "--bind", "127.0.0.1", "--acl", aclFile.toString(), "--http-port", String.valueOf(freeOrAny(options.httpPort())),
                    "--nets", netsDir.toString()));
            Optional<Path> world = Demo.worldFile(dir, scenario.world().name());
            world.ifPresent(w -> brokerArgs.addAll(List.of("--world", w.toString())));
            String host = "127.0.0.1";
            int port = options.brokerPort() != 0 ? options.brokerPort() : anyFreePort();
            brokerArgs.set(2, String.valueOf(port));
            List<String> common = List.of("--scenario", options.scenario(), "--robots", String.valueOf(options.robots()),
                    "--lost-after", String.valueOf(options.lostAfter()), "--speed", String.valueOf(options.speed()),
                    "--broker", host + ":" + port);
            // the simulator serves the CAN buses while the broker starts; it connects once the broker is up
            Child broker = start("broker", dir, brokerArgs);
            Child sim = start("sim", dir, concat(List.of("sim"), common, List.of("@" + robotArgs)));
            broker.await("jipc broker listening on ");
            String web = broker.await("web monitor on ");
            startup.put("broker", since(wallStart));
            sim.send("connect");
            out.println("broker     jipc://" + host + ":" + port + "  (process " + broker.process.pid() + "; ACL generated; robots "
                    + String.join(", ", scenario.robots()) + ")");
            out.println("operator   name ops/<anything>  token " + acl.operatorToken());
            out.println("viewer     name web/<anything>  token " + acl.viewerToken());
            out.println("web        " + web.substring("web monitor on ".length()) + "  (log in with a name and token above)");
            if (!options.headless() && Demo.hasDisplay()) {
                out.println("ide        the IDE's monitor mode is not available yet; use the web monitor");
            }
            Map<String, Integer> canPorts = new LinkedHashMap<>();
            for (int i = 0; i < scenario.robots().size(); i++) {
                String[] can = sim.await("can ").split(" ");
                canPorts.put(can[1], Integer.parseInt(can[2]));
            }
            Map<String, Child> agents = new LinkedHashMap<>();
            for (String r : scenario.robots()) {
                agents.put(r, start("agent " + r, dir, concat(List.of("agent", "--robot", r, "--can",
                        "socketcand:127.0.0.1:" + canPorts.get(r)), common, List.of("@" + robotArgs))));
            }
            Map<String, Double> revives = new LinkedHashMap<>(options.revives());
            Child fleet = start("fleet", dir, concat(List.of("fleet"), common, List.of("@" + fleetArgs)));
            for (Child c : agents.values()) {
                c.await("ready");
            }
            fleet.await("ready");
            sim.await("ready");
            startup.put("agentsAndFleet", since(wallStart));
            for (String r : options.kills().keySet()) {
                if (!agents.containsKey(r)) {
                    throw new IllegalArgumentException("--kill " + r + ": no such robot (" + String.join(", ", agents.keySet()) + ")");
                }
            }
            monitor = FleetMonitor.start(host, port, Optional.of(acl.fleetToken()), scenario, time::elapsed);
            out.println("processes  " + String.join(", ", children.stream().map(c -> c.name + " " + c.process.pid()).toList()));
            out.println("fleet      fleet/dispatch (scope *) runs " + fleetNet.name() + " for " + scenario.robots().size()
                    + " robots; speed " + options.speed() + "x"
                    + options.duration().map(d -> ", " + d + " simulated seconds").orElse(", until Ctrl-C"));
            long zero = System.currentTimeMillis() + 200;
            long zeroWall = System.nanoTime() + 200_000_000L;
            time.start(zero);
            for (Child c : children) {
                c.send("start " + zero);
            }
            awaitLocated(host, port, acl.fleetToken(), scenario.robots());
            startup.put("located", since(wallStart));
            fleet.send("run");
            long simStartWall = System.nanoTime();
            long nextStatus = System.nanoTime();
            Map<String, Double> kills = new LinkedHashMap<>(options.kills());
            List<String> failures = new ArrayList<>();
            while (true) {
                if (stop.getCount() == 0) {
                    // checked first: a signal to the whole process group (SIGTERM) also ends the parts
                    out.println("stopping (interrupted)");
                    break;
                }
                for (Child c : children) {
                    if (!c.killed && !c.process.isAlive() && failures.stream().noneMatch(f -> f.startsWith(c.name + " "))) {
                        failures.add(c.name + " exited with " + c.process.exitValue() + c.errorTail());
                        out.println("--- " + c.name + " exited with " + c.process.exitValue());
                    }
                }
                if (options.duration().isPresent() && time.elapsed() >= options.duration().get()) {
                    break;
                }
                for (var k : List.copyOf(kills.entrySet())) {
                    if (time.elapsed() >= k.getValue()) {
                        kills.remove(k.getKey());
                        Child agent = agents.get(k.getKey());
                        out.printf(Locale.ROOT, "--- t=%6.1f s: killing the agent process of %s (pid %d, SIGKILL)%n", time.elapsed(),
                                k.getKey(), agent.process.pid());
                        monitor.killed(k.getKey(), time.elapsed());
                        agent.killed = true;
                        agent.process.destroyForcibly();
                    }
                }
                for (var k : List.copyOf(revives.entrySet())) {
                    if (time.elapsed() >= k.getValue() && !kills.containsKey(k.getKey())) {
                        revives.remove(k.getKey());
                        String r = k.getKey();
                        List<String> args = new ArrayList<>(List.of("agent", "--robot", r, "--can", "socketcand:127.0.0.1:" + canPorts.get(r)));
                        monitor.pose(r).ifPresent(p -> args.addAll(List.of("--at", p[0] + "," + p[1] + "," + p[2])));
                        monitor.revived(r, time.elapsed());
                        Child again = start("agent " + r + " (again)", dir, concat(args, common, List.of("@" + robotArgs)));
                        again.send("start " + zero);
                        agents.put(r, again);
                        out.printf(Locale.ROOT, "--- t=%6.1f s: starting the agent process of %s again (pid %d)%n", time.elapsed(), r,
                                again.process.pid());
                    }
                }
                if (scenario.endsWithFleetTask() && monitor.fleetTaskEnded()) {
                    out.println("the fleet task " + fleetNet.name() + " has ended");
                    break;
                }
                if (System.nanoTime() >= nextStatus) {
                    demo.printStatus(time.elapsed(), monitor);
                    nextStatus += (long) (options.statusEverySeconds() * 1e9);
                }
                if (stop.await(50, TimeUnit.MILLISECONDS)) {
                    out.println("stopping (interrupted)");
                    break;
                }
            }
            demo.printStatus(time.elapsed(), monitor);
            double simulated = time.elapsed();
            // simulated time counts from the shared zero, before the robots were located
            double wallSeconds = (System.nanoTime() - zeroWall) / 1e9;
            summary = new LinkedHashMap<>();
            summary.put("scenario", options.scenario());
            summary.put("world", scenario.world().name());
            summary.put("processes", processes());
            summary.put("fleetTaskEnded", monitor.fleetTaskEnded());
            summary.put("simulatedSeconds", Math.round(simulated * 100) / 100.0);
            summary.put("wallSeconds", Math.round(wallSeconds * 100) / 100.0);
            summary.put("speedRequested", options.speed());
            summary.put("speedAchieved", Math.round(simulated / wallSeconds * 100) / 100.0);
            summary.put("startupSeconds", Math.round((simStartWall - wallStart) / 1e7) / 100.0);
            summary.put("startupSteps", startup);
            summary.putAll(monitor.summary());
            List<Object> errors = new ArrayList<>((List<?>) summary.get("errors"));
            errors.addAll(failures);
            summary.put("errors", errors);
            summary.put("clean", errors.isEmpty());
        } finally {
            if (monitor != null) {
                monitor.close();
            }
            stopChildren();
            time.close();
            deleteTree(dir);
        }
        demo.printSummary(summary);
        return summary;
    }

    private static double since(long wallStart) {
        return Math.round((System.nanoTime() - wallStart) / 1e7) / 100.0;
    }

    private List<Map<String, Object>> processes() {
        List<Map<String, Object>> l = new ArrayList<>();
        for (Child c : children) {
            Map<String, Object> p = new LinkedHashMap<>();
            p.put("name", c.name);
            p.put("pid", c.process.pid());
            p.put("killed", c.killed);
            p.put("aliveAtEnd", c.process.isAlive());
            l.add(p);
        }
        return l;
    }

    /** Waits (60 s of wall time at most) until every robot's navigator has published a robot_pose. */
    private static void awaitLocated(String host, int port, String token, List<String> robots) throws Exception {
        Set<String> seen = Collections.synchronizedSet(new LinkedHashSet<>());
        CountDownLatch all = new CountDownLatch(1);
        try (JipcClient c = JipcClient.builder().address(host, port).name("fleet/demo").token(token).build()) {
            c.connect().get(15, TimeUnit.SECONDS);
            c.subscribe("robot_pose", "*", m -> {
                String from = m.from();
                seen.add(from.substring(0, Math.max(0, from.indexOf('/'))));
                if (seen.containsAll(robots)) {
                    all.countDown();
                }
            });
            if (!all.await(READY_SECONDS, TimeUnit.SECONDS)) {
                List<String> missing = new ArrayList<>(robots);
                missing.removeAll(seen);
                throw new IllegalStateException(missing + " published no robot_pose within " + READY_SECONDS + " s of wall time");
            }
        }
    }

    private Child start(String name, Path dir, List<String> args) throws IOException {
        String java = ProcessHandle.current().info().command().orElse(Path.of(System.getProperty("java.home"), "bin", "java").toString());
        List<String> cmd = new ArrayList<>(List.of(java, "-Xmx384m", "-XX:+UseSerialGC", "-XX:TieredStopAtLevel=1",
                "-Djipc.log.level=" + System.getProperty("jipc.log.level", "WARN"),
                "-Dlogback.configurationFile=" + System.getProperty("logback.configurationFile", "jipc-broker-logback.xml"),
                "-cp", System.getProperty("java.class.path"), PART));
        cmd.addAll(args);
        Path errors = dir.resolve(name.replace(' ', '-') + ".err");
        Process p = new ProcessBuilder(cmd).redirectError(errors.toFile()).start();
        Child c = new Child(name, p, errors);
        children.add(c);
        return c;
    }

    /** Closes every child's input (it ends by itself), then SIGTERM, then SIGKILL; the last started first. */
    private void stopChildren() {
        List<Child> reversed = new ArrayList<>(children);
        Collections.reverse(reversed);
        for (Child c : reversed) {
            try {
                c.stdin.close();
            } catch (IOException e) {
                // gone already
            }
        }
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
        for (Child c : reversed) {
            waitFor(c.process, deadline);
            if (c.process.isAlive()) {
                c.process.destroy();
            }
        }
        deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(5);
        for (Child c : reversed) {
            waitFor(c.process, deadline);
            if (c.process.isAlive()) {
                out.println("while stopping: " + c.name + " did not end on SIGTERM; killing it");
                c.process.destroyForcibly();
            }
        }
    }

    private static void waitFor(Process p, long deadline) {
        try {
            p.waitFor(Math.max(0, deadline - System.nanoTime()), TimeUnit.NANOSECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    private static Path secret(Path file, String text) throws IOException {
        Files.createFile(file, PosixFilePermissions.asFileAttribute(PosixFilePermissions.fromString("rw-------")));
        Files.writeString(file, text);
        return file;
    }

    private static int anyFreePort() throws IOException {
        try (ServerSocket s = new ServerSocket(0, 1, InetAddress.getLoopbackAddress())) {
            return s.getLocalPort();
        }
    }

    /** {@code port} when it is free on loopback (or 0), else 0: any free port. */
    private int freeOrAny(int port) {
        if (port == 0) {
            return 0;
        }
        try (ServerSocket s = new ServerSocket(port, 1, InetAddress.getLoopbackAddress())) {
            s.setReuseAddress(true);
            return port;
        } catch (IOException e) {
            out.println("web        port " + port + " is busy; using a free port");
            return 0;
        }
    }

    @SafeVarargs
    private static List<String> concat(List<String>... parts) {
        List<String> all = new ArrayList<>();
        for (List<String> p : parts) {
            all.addAll(p);
        }
        return all;
    }

    /** Deletes {@code dir} and what it holds (the demo's nets, world copy, ACL and token files). */
    static void deleteTree(Path dir) {
        try (Stream<Path> walk = Files.walk(dir)) {
            walk.sorted(Comparator.reverseOrder()).forEach(p -> p.toFile().delete());
        } catch (IOException e) {
            // a temporary folder left behind is harmless
        }
    }
}
