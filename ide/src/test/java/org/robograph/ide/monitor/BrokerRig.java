package org.robograph.ide.monitor;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.TimeUnit;
import org.robograph.dispatch.cli.DispatchCommand;
import org.robograph.jipc.broker.BrokerConfig;
import org.robograph.jipc.broker.BrokerServer;
import org.robograph.jipc.broker.acl.AclPolicy;
import org.robograph.jipc.broker.acl.TokenHasher;
import org.robograph.jipc.client.JipcClient;
import picocli.CommandLine;

/**
 * A real broker on port 0 (optionally with an ACL: tokens {@value #ROBOT}, {@value #OPERATOR} for
 * {@code ide/ops}, {@value #VIEWER} for {@code ide/view}, who may not send requests), {@code r1/dispatch}
 * ({@code ./robograph dispatch}) and a module {@code r1/nav}, all over sockets, in the test's JVM.
 */
public final class BrokerRig {
    public static final String ROBOT = "robot-secret";
    public static final String OPERATOR = "operator-secret";
    public static final String VIEWER = "viewer-secret";

    public final BrokerServer broker;
    public final JipcClient module;
    private final DispatchCommand command = new DispatchCommand();
    private final CompletableFuture<Integer> exit;
    private final List<AutoCloseable> others = new ArrayList<>();

    private BrokerRig(BrokerServer broker, Path log, boolean secured) throws Exception {
        this.broker = broker;
        CommandLine cli = new CommandLine(command);
        List<String> args = new ArrayList<>(List.of("--name", "r1/dispatch", "--broker", "127.0.0.1:" + broker.port(),
                "--log", log.toString()));
        if (secured) {
            args.addAll(List.of("--token", ROBOT));
        }
        exit = CompletableFuture.supplyAsync(() -> cli.execute(args.toArray(String[]::new)));
        JipcClient.Builder b = JipcClient.builder().address("127.0.0.1", broker.port()).name("r1/nav");
        if (secured) {
            b.token(ROBOT);
        }
        module = b.build();
        module.connect().get(10, TimeUnit.SECONDS);
        awaitDispatcherServing();
    }

    public static BrokerRig open(Path log) throws Exception {
        return new BrokerRig(BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").build()), log, false);
    }

    public static BrokerRig secured(Path log) throws Exception {
        String yaml = """
                users:
                  - {user: robot, name: "r1/*", token: "%s", roles: [robot]}
                  - {user: operator, name: "ide/ops", token: "%s", roles: [viewer, operator]}
                  - {user: viewer, name: "ide/view", token: "%s", roles: [viewer]}
                roles:
                  robot:
                    publish: [{type: "*"}]
                    subscribe: [{type: "*"}]
                    query: [{type: "*"}]
                    define: ["*"]
                  viewer:
                    subscribe: [{type: "*"}]
                    query: [{type: "*"}]
                  operator:
                    publish: [{type: Run_Petri_Net, to: "*/dispatch"}, {type: Cancel_Petri_Net, to: "*/dispatch"}]
                """.formatted(TokenHasher.hash(ROBOT, 1000), TokenHasher.hash(OPERATOR, 1000), TokenHasher.hash(VIEWER, 1000));
        AclPolicy acl = AclPolicy.load(new ByteArrayInputStream(yaml.getBytes(StandardCharsets.UTF_8)), "rig.yaml");
        return new BrokerRig(BrokerServer.start(BrokerConfig.builder().port(0).bind("127.0.0.1").acl(acl).build()), log, true);
    }

    public int port() {
        return broker.port();
    }

    /** A monitor connected as {@code name}, closed with the rig. */
    public MonitorViewModel monitor(java.util.concurrent.Executor ui, String name, Optional<String> token) throws Exception {
        MonitorViewModel vm = new MonitorViewModel(ui);
        others.add(vm);
        vm.connect("127.0.0.1", port(), name, token).get(10, TimeUnit.SECONDS);
        return vm;
    }

    /** Until the dispatcher answers its snapshot query (it subscribes a moment after connecting). */
    private void awaitDispatcherServing() throws Exception {
        long end = System.nanoTime() + TimeUnit.SECONDS.toNanos(30);
        while (true) {
            try {
                module.query("Petri_Net_Snapshot", Map.of(), "r1/dispatch", Duration.ofSeconds(5)).get(10, TimeUnit.SECONDS);
                return;
            } catch (ExecutionException e) {
                if (System.nanoTime() > end || exit.isDone()) {
                    throw e;
                }
                TimeUnit.MILLISECONDS.sleep(50);
            }
        }
    }

    public void close() throws Exception {
        for (AutoCloseable c : others) {
            c.close();
        }
        module.close();
        command.stop();
        exit.get(10, TimeUnit.SECONDS);
        broker.close();
    }
}
