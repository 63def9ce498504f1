package org.robograph.agent.app;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.CompletionStage;
import java.util.concurrent.TimeUnit;
import org.robograph.agent.control.FaceModule;
import org.robograph.agent.control.SpeechModule;
import org.robograph.agent.hw.BaseServer;
import org.robograph.agent.hw.BatteryServer;
import org.robograph.agent.hw.HeadServer;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.agent.hw.SonarServer;
import org.robograph.agent.nav.AStarPlanner;
import org.robograph.agent.nav.FollowPathModule;
import org.robograph.agent.nav.LocalizeModule;
import org.robograph.agent.nav.NavigatorModule;
import org.robograph.agent.nav.OccupancyGrid;
import org.robograph.agent.nav.PathFollower;
import org.robograph.agent.nav.RobotMap;
import org.robograph.agent.nav.RobotPose;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.NetSource;
import org.robograph.dispatch.bus.JipcBus;
import org.robograph.dispatch.engine.Scheduler;
import org.robograph.jipc.client.JipcClient;

/**
 * One robot's agent: hardware servers on the CAN bus, control modules and the robot's dispatcher
 * ({@code robot/dispatch}), every one a separate JIPC client. {@link #start(Config)} returns once every
 * module is connected, has defined its types and subscribed. The modules and the dispatcher's loop run
 * on lanes of the context's {@link AgentThreads}; the dispatcher's client keeps a handler thread of its
 * own, because the dispatcher answers snapshot queries by waiting for its loop.
 */
public final class Agent implements AutoCloseable {

    /** Everything an agent needs. {@code groundTruth}: correct localisation from the simulator's ground truth. */
    public record Config(ModuleContext context, CanNodes can, RobotMap map, RobotPose start, RobotGeometry geometry,
                         boolean groundTruth, NetSource nets) {
    }

    /** Robots of one process usually share their map: rasterise it once. */
    private static final OccupancyGrid.Cache GRIDS = new OccupancyGrid.Cache(4);

    private final List<RobotModule> modules;
    private final JipcClient dispatchClient;
    private final AgentThreads.Lane loop;
    private final Dispatcher dispatcher;

    private Agent(List<RobotModule> modules, JipcClient dispatchClient, AgentThreads.Lane loop, Dispatcher dispatcher) {
        this.modules = modules;
        this.dispatchClient = dispatchClient;
        this.loop = loop;
        this.dispatcher = dispatcher;
    }

    public static Agent start(Config c) throws Exception {
        ModuleContext ctx = c.context();
        List<RobotModule> modules = new ArrayList<>();
        JipcClient dc = null;
        AgentThreads.Lane loop = null;
        try {
            modules.add(new BaseServer(ctx, c.can().open(ctx.clientName("base")), c.geometry()));
            modules.add(new SonarServer(ctx, c.can().open(ctx.clientName("sonar")), c.geometry()));
            modules.add(new HeadServer(ctx, c.can().open(ctx.clientName("head"))));
            modules.add(new BatteryServer(ctx, c.can().open(ctx.clientName("battery"))));
            modules.add(new LocalizeModule(ctx, c.start(), c.groundTruth(), 0.02, Math.toRadians(1), 7));
            OccupancyGrid grid = GRIDS.of(c.map(), 0.05, c.geometry().radius() + 0.03);
            modules.add(new NavigatorModule(ctx, new AStarPlanner(grid)));
            modules.add(new FollowPathModule(ctx, c.geometry(), PathFollower.Tuning.DEFAULT));
            modules.add(new SpeechModule(ctx));
            modules.add(new FaceModule(ctx));
            for (RobotModule m : modules) {
                m.start();
            }
            String name = ctx.clientName("dispatch");
            dc = JipcClient.builder().address(ctx.brokerHost(), ctx.brokerPort()).name(name)
                    .token(ctx.token().orElse(null)).build();
            dc.connect().get(15, TimeUnit.SECONDS);
            // the dispatcher's own message types, so that the catalog (and the IDE palette, the web monitor) knows them
            for (String[] t : new String[][] {
                    {Dispatcher.RUN, "Request: run a net (net, id, owner, priority, mode, args)."},
                    {Dispatcher.CANCEL, "Request: cancel a task (id, priority, reason)."},
                    {Dispatcher.ACCEPTED, "A run request was accepted (id, queued position)."},
                    {Dispatcher.REJECTED, "A run or cancel request was refused (id, reason)."},
                    {Dispatcher.END, "A task ended (id, net, status ok|cancelled|error, result, error)."},
                    {Dispatcher.STATUS, "A dispatcher status event (queued, started, fired, suspended, resumed, ended, dequeued)."},
                    {Dispatcher.SNAPSHOT, "Query a dispatcher's state: loaded nets, instances, markings, queues."}}) {
                dc.define(t[0], null, false, t[1]);
            }
            loop = ctx.threads().lane(name);
            AgentThreads.Lane l = loop;
            RobotTime time = ctx.time();
            Scheduler scheduler = (delayNanos, task) -> {
                RobotTime.Cancellable t = time.schedule(Duration.ofNanos(Math.max(0, delayNanos)), () -> l.execute(task));
                return t::cancel;
            };
            Dispatcher d = new Dispatcher(Dispatcher.Config.named(name), new JipcBus(dc), time.clock(), scheduler,
                    loop, c.nets());
            dc.catalog().get(15, TimeUnit.SECONDS);
            return new Agent(Collections.unmodifiableList(modules), dc, loop, d);
        } catch (Exception | Error e) {
            modules.forEach(RobotModule::close);
            if (dc != null) {
                dc.close();
            }
            if (loop != null) {
                loop.close();
            }
            throw e;
        }
    }

    public List<RobotModule> modules() {
        return modules;
    }

    public Dispatcher dispatcher() {
        return dispatcher;
    }

    /**
     * Completes when the robot knows where it is (its navigator has the first {@code robot_pose}). A
     * simulation started at many times real time can take seconds of robot time to get there on a
     * cold JVM, so whoever starts a task right after start-up waits for this first.
     */
    public CompletionStage<Void> located() {
        return modules.stream().filter(NavigatorModule.class::isInstance).map(NavigatorModule.class::cast)
                .findFirst().orElseThrow().located();
    }

    @Override
    public void close() {
        dispatcher.close();
        dispatchClient.close();
        loop.close();
        modules.forEach(RobotModule::close);
    }
}
