package org.robograph.dispatch.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.dispatch.RealTimeDispatcher;
import org.robograph.dispatch.bus.JipcBus;
import org.robograph.jipc.client.JipcClient;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code ./robograph dispatch --name r1/dispatch --broker HOST:PORT ...}: a dispatcher on a JIPC broker. */
@Command(name = "dispatch", mixinStandardHelpOptions = true,
        description = "Run a dispatcher connected to a JIPC broker until stopped (Ctrl-C).")
public final class DispatchCommand implements Callable<Integer> {
    @Option(names = "--name", required = true, paramLabel = "NAME", description = "client name, e.g. r1/dispatch")
    String name;

    @Option(names = "--broker", required = true, paramLabel = "HOST:PORT", description = "the JIPC broker")
    String broker;

    @Option(names = "--token", paramLabel = "T", description = "authentication token")
    String token;

    @Option(names = "--nets", paramLabel = "DIR", arity = "1..*", description = "folders of *.net.xml, searched before the built-in library")
    List<Path> nets = new ArrayList<>();

    @Option(names = "--log", paramLabel = "FILE", description = "write the dispatcher log (*.log.xml) here")
    Path log;

    @Option(names = "--log-max-bytes", paramLabel = "N", defaultValue = "67108864", description = "rotate the log above this size")
    long logMaxBytes;

    @Option(names = "--journal", paramLabel = "DIR", description = "recovery journal folder; tasks found there resume")
    Path journal;

    @Option(names = "--scope", paramLabel = "PATTERN", description = "sender scope (default: the name's namespace, e.g. r1/*)")
    String scope;

    @Option(names = "--connect-timeout", paramLabel = "SECONDS", defaultValue = "30")
    int connectTimeout;

    /** Set once the dispatcher runs; tests and embedders stop it with {@link #stop()}. */
    private final CountDownLatch stopped = new CountDownLatch(1);
    private volatile Dispatcher running;

    @Override
    public Integer call() throws Exception {
        int colon = broker.lastIndexOf(':');
        if (colon <= 0) {
            System.err.println("robograph dispatch: --broker must be HOST:PORT, got '" + broker + "'");
            return 2;
        }
        int port;
        try {
            port = Integer.parseInt(broker.substring(colon + 1));
        } catch (NumberFormatException e) {
            System.err.println("robograph dispatch: bad port in --broker '" + broker + "'");
            return 2;
        }
        LibraryNetSource library;
        try {
            library = LibraryNetSource.of(nets);
        } catch (IllegalArgumentException e) {
            System.err.println("robograph dispatch: " + e.getMessage());
            return 2;
        }
        JipcClient.Builder b = JipcClient.builder().address(broker.substring(0, colon), port).name(name);
        if (token != null) {
            b.token(token);
        }
        JipcClient client = b.build();
        try {
            client.connect().get(connectTimeout, TimeUnit.SECONDS);
        } catch (Exception e) {
            String why = e instanceof java.util.concurrent.TimeoutException ? "no welcome within " + connectTimeout + " s"
                    : e.getCause() != null ? String.valueOf(e.getCause().getMessage()) : String.valueOf(e.getMessage());
            System.err.println("robograph dispatch: cannot connect to " + broker + " as " + name + ": " + why);
            client.close();
            return 1;
        }
        for (String type : List.of(Dispatcher.RUN, Dispatcher.CANCEL, Dispatcher.ACCEPTED, Dispatcher.REJECTED,
                Dispatcher.END, Dispatcher.STATUS)) {
            client.define(type, null, false, "RoboGraph dispatcher message (NET-FORMAT.md)");
        }
        Dispatcher.Config config = Dispatcher.Config.named(name);
        if (scope != null) {
            config = config.withScope(scope);
        }
        RealTimeDispatcher rt;
        try {
            rt = RealTimeDispatcher.start(config, new JipcBus(client), library, Optional.ofNullable(log), logMaxBytes,
                    Optional.ofNullable(journal));
        } catch (RuntimeException e) {
            System.err.println("robograph dispatch: cannot start: " + e.getMessage());
            client.close();
            return 1;
        }
        if (rt.restored() > 0) {
            System.err.println("robograph dispatch: resumed " + rt.restored() + " task(s) from " + journal);
        }
        Dispatcher d = rt.dispatcher();
        running = d;
        System.err.println("robograph dispatch: " + name + " on " + broker + ", scope " + config.scope()
                + ", nets " + library.library().names());
        Thread hook = new Thread(this::stop);
        Runtime.getRuntime().addShutdownHook(hook);
        stopped.await();
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException shuttingDown) {
            // the JVM is exiting: the hook is what stopped us
        }
        rt.close();
        client.close();
        return 0;
    }

    /** Stops a running {@link #call()}. */
    public void stop() {
        stopped.countDown();
    }

    /** The dispatcher once running (for embedding). */
    public Dispatcher dispatcher() {
        return running;
    }
}
