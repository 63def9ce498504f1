package org.robograph.agent.nav;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.robograph.agent.app.ModuleContext;
import static org.robograph.agent.app.WireNumbers.fine;
import org.robograph.agent.app.RobotModule;
import org.robograph.jipc.client.Message;

/**
 * Localisation ({@code robot/localize}): maps odometry into the map frame from a known start pose and
 * publishes {@code robot_pose{x,y,theta}} (a {@code latest} type) for every odometry message: 20 Hz of robot
 * time while the robot moves, 4 Hz while it stands (the base server's odometry rate). Optionally
 * it corrects the drift from the simulator's {@code ground_truth} (at most once per
 * {@link #CORRECTION_PERIOD} s), with Gaussian noise standing in for a real localiser's error.
 */
public final class LocalizeModule extends RobotModule {
    public static final double CORRECTION_PERIOD = 1.0;

    private final boolean correct;
    private final double noiseXY;
    private final double noiseTheta;
    private final Random random;
    private double tx;
    private double ty;
    private double tth;
    private double ox;
    private double oy;
    private double oth;
    private double lastCorrection = Double.NEGATIVE_INFINITY;

    /** Without correction: {@code correct} false. Noise in m and rad (standard deviations). */
    public LocalizeModule(ModuleContext context, RobotPose start, boolean correct, double noiseXY, double noiseTheta,
                          long seed) {
        super(context, "localize");
        this.tx = start.x();
        this.ty = start.y();
        this.tth = start.theta();
        this.correct = correct;
        this.noiseXY = noiseXY;
        this.noiseTheta = noiseTheta;
        this.random = new Random(seed);
    }

    @Override
    protected void onStart() {
        define("robot_pose", Map.of("x", "number", "y", "number", "theta", "number", "t", "number"), List.of("x", "y", "theta"),
                true, "The robot's estimated pose on the map: m, m, rad; t: robot time of the odometry it is from, s.");
        on("odometry", this::onOdometry);
        if (correct) {
            on("ground_truth", this::onTruth);
        }
    }

    private void onOdometry(Message m) {
        ox = number(m.data(), "x", 0);
        oy = number(m.data(), "y", 0);
        oth = number(m.data(), "theta", 0);
        RobotPose p = mapPose();
        Map<String, Object> d = new LinkedHashMap<>();
        d.put("x", fine(p.x()));
        d.put("y", fine(p.y()));
        d.put("theta", fine(p.theta()));
        if (m.data().get("t") instanceof Number t) {
            d.put("t", t);
        }
        publish("robot_pose", d);
    }

    /** The odometry pose mapped through the current odometry-to-map transform. */
    RobotPose mapPose() {
        double c = Math.cos(tth);
        double s = Math.sin(tth);
        return new RobotPose(tx + c * ox - s * oy, ty + s * ox + c * oy, PathFollower.normalize(tth + oth));
    }

    private void onTruth(Message m) {
        double t = now();
        if (t - lastCorrection < CORRECTION_PERIOD) {
            return;
        }
        lastCorrection = t;
        double mx = number(m.data(), "x", 0) + noiseXY * random.nextGaussian();
        double my = number(m.data(), "y", 0) + noiseXY * random.nextGaussian();
        double mth = number(m.data(), "theta", 0) + noiseTheta * random.nextGaussian();
        // choose the transform so that the current odometry pose maps onto the measurement
        tth = PathFollower.normalize(mth - oth);
        double c = Math.cos(tth);
        double s = Math.sin(tth);
        tx = mx - (c * ox - s * oy);
        ty = my - (s * ox + c * oy);
    }
}
