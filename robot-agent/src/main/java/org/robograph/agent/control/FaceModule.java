package org.robograph.agent.control;

import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.robograph.agent.app.ModuleContext;
import org.robograph.agent.app.RobotModule;
import org.robograph.agent.app.RobotTime;

/**
 * Facing people ({@code robot/face}): on {@code face_people} it turns the head towards the nearest person
 * of the latest {@code people} detection ({@code people: [{name, bearing, distance}]}, bearing from the
 * heading in rad) with {@code head_command}, and publishes {@code face_done{ok, person, pan}} once
 * {@code head_position} shows the head there (within 2 degrees, not moving); {@code ok} false when
 * nobody is detected or the head does not get there within {@link #HEAD_TIMEOUT}.
 */
public final class FaceModule extends RobotModule {
    public static final Duration HEAD_TIMEOUT = Duration.ofSeconds(5);
    private static final double DETECTION_FRESH = 1.0;

    private List<FaceTarget.Person> people = List.of();
    private double peopleAt = Double.NEGATIVE_INFINITY;
    private FaceTarget.Aim pending;
    private RobotTime.Cancellable timeout;

    public FaceModule(ModuleContext context) {
        super(context, "face");
    }

    @Override
    protected void onStart() {
        define("head_command", Map.of("pan", "number", "tilt", "number"), List.of("pan", "tilt"), false,
                "Head target: pan and tilt in degrees (+pan = left, +tilt = up).");
        define("face_done", Map.of("ok", "boolean", "person", "string", "pan", "number", "reason", "string"),
                List.of("ok"), false, "face_people finished: the head faces the nearest person (ok) or why not.");
        on("people", m -> {
            List<FaceTarget.Person> seen = new ArrayList<>();
            if (m.data().get("people") instanceof List<?> list) {
                for (Object o : list) {
                    if (o instanceof Map<?, ?> p && p.get("bearing") instanceof Number b && p.get("distance") instanceof Number d) {
                        seen.add(new FaceTarget.Person(String.valueOf(p.get("name")), b.doubleValue(), d.doubleValue()));
                    }
                }
            }
            people = seen;
            peopleAt = now();
        });
        on("head_position", m -> {
            if (pending != null && Math.abs(number(m.data(), "pan", 1e9) - pending.panDegrees()) <= 2
                    && !Boolean.TRUE.equals(m.data().get("moving"))) {
                done(true, "");
            }
        });
        on("face_people", m -> face());
    }

    private void face() {
        var aim = now() - peopleAt <= DETECTION_FRESH ? FaceTarget.aim(people) : java.util.Optional.<FaceTarget.Aim>empty();
        if (aim.isEmpty()) {
            Map<String, Object> d = new LinkedHashMap<>();
            d.put("ok", false);
            d.put("person", "");
            d.put("reason", "nobody detected");
            publish("face_done", d);
            return;
        }
        pending = aim.get();
        publish("head_command", Map.of("pan", pending.panDegrees(), "tilt", 0.0));
        if (timeout != null) {
            timeout.cancel();
        }
        timeout = after(HEAD_TIMEOUT, () -> {
            if (pending != null) {
                done(false, "head did not reach " + pending.panDegrees() + " degrees in " + HEAD_TIMEOUT.toSeconds() + " s");
            }
        });
    }

    private void done(boolean ok, String reason) {
        Map<String, Object> d = new LinkedHashMap<>();
        d.put("ok", ok);
        d.put("person", pending.person().name());
        d.put("pan", pending.panDegrees());
        d.put("reason", reason);
        pending = null;
        if (timeout != null) {
            timeout.cancel();
        }
        publish("face_done", d);
    }
}
