package org.robograph.systest.robot;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Map;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.client.Message;
import org.robograph.sim.kinematics.Pose;

/** SHOW_POINT from the library: GO_POINT as sub-net PN1, then say_text and face_people in parallel. */
@Tag("socket")
class ShowPointSystemTest {
    private RobotHarness h;

    @AfterEach
    void tearDown() {
        if (h != null) {
            h.close();
        }
    }

    @Test
    void goesThereThenSaysItsTextAndFacesThePersonInParallel() throws Exception {
        // in room C, where bob sits at (13.5, 10.5)
        h = RobotHarness.start(new Pose(12.0, 8.5, 0));
        Map<String, Object> end = h.run("SHOW_POINT", "show1", Map.of("x", 12.5, "y", 10.0, "text", "This is room C."))
                .get(40, TimeUnit.SECONDS);
        assertThat(end).containsEntry("status", "ok").containsEntry("result", "ok");
        Message stopped = h.await("autonomous_stopped", d -> true, 1);
        assertThat(stopped.data()).containsEntry("reached", true);
        Message say = h.await("say_text", d -> true, 1);
        Message face = h.await("face_people", d -> true, 1);
        assertThat(say.data()).containsEntry("text", "This is room C.");
        assertThat(say.seq()).isGreaterThan(stopped.seq());
        assertThat(face.seq()).isGreaterThan(stopped.seq());
        Message faced = h.await("face_done", d -> true, 1);
        Message said = h.await("say_done", d -> true, 1);
        assertThat(faced.data()).containsEntry("ok", true).containsEntry("person", "bob");
        // both actions were under way at once: each was requested before the other finished
        assertThat(say.seq()).isLessThan(faced.seq());
        assertThat(face.seq()).isLessThan(said.seq());
        // the head points at bob (13.5, 10.5) from where the robot stands
        Pose p = h.truePose();
        double expected = Math.toDegrees(Math.atan2(Math.sin(Math.atan2(10.5 - p.y(), 13.5 - p.x()) - p.heading()),
                Math.cos(Math.atan2(10.5 - p.y(), 13.5 - p.x()) - p.heading())));
        assertThat(((Number) faced.data().get("pan")).doubleValue()).isCloseTo(expected, org.assertj.core.api.Assertions.within(5.0));
    }

    @Test
    void failingGoPointTakesTheErrorBranch() throws Exception {
        h = RobotHarness.start(new Pose(12.0, 8.5, 0));
        // (15, 9.5) lies on the wall between rooms C and D: GO_POINT ends not_reached
        Map<String, Object> end = h.run("SHOW_POINT", "show2", Map.of("x", 15.0, "y", 9.5)).get(40, TimeUnit.SECONDS);
        assertThat(end).containsEntry("status", "ok").containsEntry("result", "error");
        assertThat(h.messages("say_text")).isEmpty();
        assertThat(h.messages("face_people")).isEmpty();
    }
}
