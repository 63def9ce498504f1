package org.robograph.agent.hw;

import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.robograph.agent.app.ModuleContext;
import static org.robograph.agent.app.WireNumbers.fine;
import org.robograph.agent.app.RateGate;
import org.robograph.agent.app.RobotModule;
import org.robograph.agent.app.RobotTime;
import org.robograph.agent.can.CanBus;
import org.robograph.agent.can.CanBusException;
import org.robograph.agent.can.CanFilter;
import org.robograph.agent.can.device.DeviceCodec;
import org.robograph.agent.can.device.DeviceMessage;
import org.robograph.agent.can.device.DeviceNode;
import org.robograph.agent.can.device.HeartbeatMonitor;

/**
 * The base server ({@code robot/base}): {@code velocity_command{v,w}} in becomes wheel set-point frames
 * (repeated at 10 Hz for up to 0.5 s after the last command, then a stop); encoder frames (50 Hz) become
 * {@code odometry{x,y,theta,v,w}} at 20 Hz while the wheels turn and 4 Hz while they stand; motor status
 * and bumpers are published on change. It supervises the
 * heartbeat of every device node and publishes {@code hardware_fault{node,reason}} for a node silent longer
 * than its timeout, {@code hardware_recovered{node}} when it comes back, and sends the agent's own heartbeat.
 */
public final class BaseServer extends RobotModule {
    public static final Duration HEARTBEAT_TIMEOUT = Duration.ofSeconds(1);
    private static final List<DeviceNode> SUPERVISED = List.of(DeviceNode.MOTOR, DeviceNode.SONAR, DeviceNode.BUMPER,
            DeviceNode.HEAD, DeviceNode.BATTERY);
    private static final double COMMAND_HOLD = 0.5;
    /** Odometry while the wheels turn: 20 Hz of robot time (the encoders report at 50 Hz). */
    public static final double ODOMETRY_PERIOD = 0.05;
    /** Odometry while the encoder counts do not change: 4 Hz, so that a still robot's pose stays fresh. */
    public static final double ODOMETRY_KEEP_ALIVE = 0.25;

    private final CanBus bus;
    private final CanServerSupport can;
    private final RobotGeometry geometry;
    private final Odometry odometry;
    private final List<RobotTime.Cancellable> timers = new ArrayList<>();
    private HeartbeatMonitor monitor;
    private DeviceMessage.WheelVelocityCommand setPoint = new DeviceMessage.WheelVelocityCommand(0, 0);
    private double lastCommandAt = Double.NEGATIVE_INFINITY;
    private boolean stopSent = true;
    private final RateGate<DeviceMessage.EncoderCounts> odometryGate = new RateGate<>(ODOMETRY_PERIOD, ODOMETRY_KEEP_ALIVE);
    private DeviceMessage.MotorStatus lastMotor;
    private DeviceMessage.BumperState lastBumpers;
    private final double bootTime;

    public BaseServer(ModuleContext context, CanBus bus, RobotGeometry geometry) {
        super(context, "base");
        this.bus = bus;
        this.can = new CanServerSupport(name(), bus);
        this.geometry = geometry;
        this.odometry = new Odometry(geometry);
        this.bootTime = context.time().seconds();
    }

    @Override
    protected void onStart() {
        define("odometry", Map.of("x", "number", "y", "number", "theta", "number", "v", "number", "w", "number", "t", "number"),
                List.of("x", "y", "theta"), true,
                "Wheel odometry in the odometry frame (starts at 0,0,0): m, rad, m/s, rad/s; t: robot time of the encoder reading, s.");
        define("motor_status", Map.of("left_stalled", "boolean", "right_stalled", "boolean", "emergency_stop", "boolean"),
                List.of(), false, "Motor controller flags, on change.");
        define("bumpers", Map.of("pressed", "list", "emergency_stop", "boolean"), List.of("pressed"), false,
                "Pressed bumpers (front, right, rear, left) and the emergency-stop button, on change.");
        define("hardware_fault", Map.of("node", "string", "reason", "string", "silent_ms", "integer", "time", "number"),
                List.of("node", "reason"), false,
                "A CAN node failed: silent longer than its heartbeat timeout (silent_ms, robot time s), or reporting a fault.");
        define("hardware_recovered", Map.of("node", "string"), List.of("node"), false, "A node reported faulty is back.");
        monitor = new HeartbeatMonitor(context.time().clock(), new HeartbeatMonitor.Listener() {
            @Override
            public void silent(int nodeId, Duration silentFor) {
                publish("hardware_fault", Map.of("node", nodeName(nodeId), "silent_ms", silentFor.toMillis(), "time", now(),
                        "reason", "no heartbeat for " + silentFor.toMillis() + " ms (timeout " + HEARTBEAT_TIMEOUT.toMillis() + " ms)"));
            }

            @Override
            public void recovered(int nodeId) {
                publish("hardware_recovered", Map.of("node", nodeName(nodeId)));
            }
        });
        for (DeviceNode n : SUPERVISED) {
            monitor.watch(n.id(), HEARTBEAT_TIMEOUT);
        }
        on("velocity_command", m -> command(number(m.data(), "v", 0), number(m.data(), "w", 0)));
        try {
            bus.setFilters(List.of(CanFilter.standard(DeviceCodec.ENCODER_ID), CanFilter.standard(DeviceCodec.MOTOR_STATUS_ID),
                    CanFilter.standard(DeviceCodec.BUMPER_ID), CanFilter.standard(DeviceCodec.HEARTBEAT, 0x780)));
        } catch (CanBusException e) {
            throw new IllegalStateException(name() + ": cannot set CAN filters: " + e.getMessage(), e);
        }
        // heartbeats are taken and checked on the receiving and timer threads, so that a backlog of
        // work on the module's lane cannot delay them or raise a false alarm; the lane gets only what
        // is to be published (odometry at its rate, a fault, a change), not every frame of the bus
        bus.onReceive(frame -> {
            monitor.onFrame(frame);
            can.decode(frame).ifPresent(this::received);
        });
        timers.add(context.time().every(Duration.ofMillis(50), monitor::check));
        timers.add(every(Duration.ofMillis(100), this::repeatSetPoint));
        timers.add(every(Duration.ofMillis(250), () -> can.send(new DeviceMessage.Heartbeat(DeviceNode.AGENT.id(),
                DeviceMessage.NodeState.OPERATIONAL, Math.round((now() - bootTime) * 1000) & 0xFFFF_FFFFL))));
    }

    private static String nodeName(int id) {
        return DeviceNode.byId(id).map(n -> n.name().toLowerCase()).orElse("node_0x" + Integer.toHexString(id));
    }

    /** Body velocity (m/s, rad/s) to wheel set-points, scaled down together to respect the wheel speed limit. */
    static DeviceMessage.WheelVelocityCommand wheelSetPoints(double v, double w, RobotGeometry g) {
        double left = v - w * g.trackWidth() / 2;
        double right = v + w * g.trackWidth() / 2;
        double max = Math.max(Math.abs(left), Math.abs(right));
        if (max > g.maxWheelSpeed()) {
            left *= g.maxWheelSpeed() / max;
            right *= g.maxWheelSpeed() / max;
        }
        return new DeviceMessage.WheelVelocityCommand((int) Math.round(left * 1000), (int) Math.round(right * 1000));
    }

    private void command(double v, double w) {
        setPoint = wheelSetPoints(v, w, geometry);
        lastCommandAt = now();
        stopSent = false;
        can.send(setPoint);
    }

    private void repeatSetPoint() {
        if (now() - lastCommandAt <= COMMAND_HOLD) {
            can.send(setPoint);
        } else if (!stopSent) {
            stopSent = true;
            setPoint = new DeviceMessage.WheelVelocityCommand(0, 0);
            can.send(setPoint);
        }
    }

    /**
     * A decoded frame, on the CAN receive thread (frames of one bus arrive one at a time; the lock only
     * makes that explicit). Odometry integrates every encoder frame here and goes out at
     * {@link #ODOMETRY_PERIOD} while the wheels turn, at {@link #ODOMETRY_KEEP_ALIVE} while they stand.
     */
    private synchronized void received(DeviceMessage m) {
        if (m instanceof DeviceMessage.Heartbeat h) {
            if (h.state() == DeviceMessage.NodeState.FAULT) {
                execute(() -> publish("hardware_fault", Map.of("node", nodeName(h.nodeId()), "reason", "node reports fault state")));
            }
        } else if (m instanceof DeviceMessage.EncoderCounts e) {
            double t = now();
            odometry.update(e.leftTicks(), e.rightTicks(), t);
            if (odometryGate.offer(e, t)) {
                Map<String, Object> d = new LinkedHashMap<>();
                d.put("x", fine(odometry.x()));
                d.put("y", fine(odometry.y()));
                d.put("theta", fine(odometry.theta()));
                d.put("v", fine(odometry.v()));
                d.put("w", fine(odometry.w()));
                d.put("t", fine(t));
                execute(() -> publish("odometry", d));
            }
        } else if (m instanceof DeviceMessage.MotorStatus s && !s.equals(lastMotor)) {
            lastMotor = s;
            execute(() -> publish("motor_status", Map.of("left_stalled", s.leftStalled(), "right_stalled", s.rightStalled(),
                    "emergency_stop", s.emergencyStopped())));
        } else if (m instanceof DeviceMessage.BumperState b && !b.equals(lastBumpers)) {
            lastBumpers = b;
            List<String> pressed = new ArrayList<>();
            String[] names = {"front", "right", "rear", "left"};
            for (int i = 0; i < names.length; i++) {
                if (b.pressed(i)) {
                    pressed.add(names[i]);
                }
            }
            execute(() -> publish("bumpers", Map.of("pressed", pressed, "emergency_stop", b.emergencyStop())));
        }
    }

    @Override
    protected void onClose() {
        timers.forEach(RobotTime.Cancellable::cancel);
        bus.close();
    }
}
