package org.robograph.sim.fleet;

import java.time.Duration;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.TimeUnit;
import org.robograph.agent.app.RobotTime;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.DispatcherThread;
import org.robograph.dispatch.NetSource;
import org.robograph.dispatch.bus.JipcBus;
import org.robograph.dispatch.engine.Scheduler;
import org.robograph.jipc.client.JipcClient;

/**
 * The fleet-level dispatcher {@code fleet/dispatch}: scope {@code *} (it sees every robot's messages and
 * tells them apart by sender), its own JIPC client, timers on the given time (the simulation's in a demo).
 */
public final class FleetDispatcher implements AutoCloseable {
    public static final String NAME = "fleet/dispatch";

    private final JipcClient client;
    private final DispatcherThread loop;
    private final Dispatcher dispatcher;

    private FleetDispatcher(JipcClient client, DispatcherThread loop, Dispatcher dispatcher) {
        this.client = client;
        this.loop = loop;
        this.dispatcher = dispatcher;
    }

    public static FleetDispatcher start(String host, int port, Optional<String> token, RobotTime time, NetSource nets)
            throws Exception {
        JipcClient c = JipcClient.builder().address(host, port).name(NAME).token(token.orElse(null)).build();
        DispatcherThread loop = null;
        try {
            c.connect().get(15, TimeUnit.SECONDS);
            for (String t : new String[] {Dispatcher.RUN, Dispatcher.CANCEL, Dispatcher.ACCEPTED, Dispatcher.REJECTED,
                    Dispatcher.END, Dispatcher.STATUS, Dispatcher.SNAPSHOT}) {
                c.define(t, null, false, "Fleet dispatcher: " + t + " (NET-FORMAT.md, dispatcher messages).");
            }
            c.define("intrusion_alarm", Map.of("fields", Map.of("x", "number", "y", "number"), "required",
                    java.util.List.of("x", "y")), false, "An intruder seen at (x, y) on the map (m).");
            loop = new DispatcherThread(NAME);
            DispatcherThread l = loop;
            Scheduler scheduler = (delayNanos, task) -> {
                RobotTime.Cancellable t = time.schedule(Duration.ofNanos(Math.max(0, delayNanos)), () -> l.execute(task));
                return t::cancel;
            };
            Dispatcher d = new Dispatcher(Dispatcher.Config.named(NAME).withScope("*"), new JipcBus(c), time.clock(),
                    scheduler, loop, nets);
            c.catalog().get(15, TimeUnit.SECONDS);
            return new FleetDispatcher(c, loop, d);
        } catch (Exception | Error e) {
            c.close();
            if (loop != null) {
                loop.close();
            }
            throw e;
        }
    }

    public Dispatcher dispatcher() {
        return dispatcher;
    }

    /** Starts a fleet task as if {@code requester} had asked for it (a parallel task of priority 0). */
    public void run(String requester, String net, String id, Map<String, Object> args) {
        dispatcher.request(requester, Map.of("net", net, "id", id, "args", args));
    }

    @Override
    public void close() {
        dispatcher.close();
        client.close();
        loop.close();
    }
}
