package org.robograph.sim.run;

import java.util.Optional;
import org.robograph.agent.app.Agent;
import org.robograph.agent.app.CanNodes;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.hw.RobotGeometry;
import org.robograph.agent.nav.RobotPose;
import org.robograph.dispatch.NetSource;
import org.robograph.sim.kinematics.Pose;
import org.robograph.sim.world.SimClock;
import org.robograph.sim.world.World;

/**
 * One simulated robot with its agent, connected to a broker: the simulation (world, CAN devices,
 * {@code robot/sim}) and the agent's modules and dispatcher, each a JIPC client, all on the
 * simulation's clock. The loop starts paced at {@code speed} times real time.
 */
public final class SimulatedSystem implements AutoCloseable {
    private final Simulation simulation;
    private final Agent agent;
    private final String robot;

    private SimulatedSystem(Simulation simulation, Agent agent, String robot) {
        this.simulation = simulation;
        this.agent = agent;
        this.robot = robot;
    }

    /**
     * Starts robot {@code robot} at {@code start} in {@code world}; {@code speed} simulated seconds per wall
     * second; {@code groundTruth}: localisation corrected from the simulator's ground truth.
     */
    public static SimulatedSystem start(World world, String robot, Pose start, double speed, boolean groundTruth,
                                        NetSource nets, String brokerHost, int brokerPort, Optional<String> token)
            throws Exception {
        Simulation sim = new Simulation(world, SimClock.faster(Simulation.epoch(), speed));
        try {
            Simulation.SimulatedRobot r = sim.addRobot(robot, start);
            sim.connect(brokerHost, brokerPort, token);
            ModuleContext ctx = new ModuleContext(robot, brokerHost, brokerPort, token, sim.robotTime());
            Agent agent = Agent.start(new Agent.Config(ctx, CanNodes.loopback(r.network()), WorldMaps.of(world),
                    new RobotPose(start.x(), start.y(), start.heading()), RobotGeometry.STANDARD, groundTruth, nets));
            sim.start();
            return new SimulatedSystem(sim, agent, robot);
        } catch (Exception | Error e) {
            sim.close();
            throw e;
        }
    }

    public Simulation simulation() {
        return simulation;
    }

    public Agent agent() {
        return agent;
    }

    public String robot() {
        return robot;
    }

    @Override
    public void close() {
        agent.close();
        simulation.close();
    }
}
