package org.robograph.dispatch;

import static org.assertj.core.api.Assertions.assertThat;
import static org.robograph.dispatch.TestRig.map;

import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.robograph.nets.library.NetLibrary;

/** The paper's nets from the built-in library, driven by hand-made module replies. */
class LibraryNetsTest {
    private static final NetLibrary LIBRARY = NetLibrary.builtIn();

    private static TestRig rig() {
        TestRig rig = new TestRig();
        for (String name : List.of("GO_POINT", "GO_POINT_SIMPLE", "SHOW_POINT", "PATROL")) {
            rig.add(LIBRARY.find(name).orElseThrow());
        }
        return rig;
    }

    @Test
    void goPointReachesTheGoal() {
        TestRig rig = rig().run("GO_POINT", "g", "x", 1.5, "y", 2);
        assertThat(rig.ofType("set_goal")).singleElement().satisfies(m -> assertThat(m.data()).containsEntry("x", 1.5));
        rig.send("navigator_plan", "ok", true);
        assertThat(rig.types()).contains("follow_path");
        rig.send("autonomous_stopped", "reached", true);
        assertThat(rig.end("g")).containsEntry("status", "ok").containsEntry("result", "reached");
    }

    @Test
    void goPointEndsNotReachedWhenTheNavigatorFindsNoPath() {
        TestRig rig = rig().run("GO_POINT", "g", "x", 1, "y", 2).send("navigator_plan", "ok", false);
        assertThat(rig.types()).doesNotContain("follow_path");
        assertThat(rig.end("g")).containsEntry("status", "ok").containsEntry("result", "not_reached");
    }

    @Test
    void goPointTimesOutAndStopsTheRobot() {
        TestRig rig = rig().run("GO_POINT", "g", "x", 1, "y", 2, "timeout", 30).send("navigator_plan", "ok", true);
        rig.advance(29.9);
        assertThat(rig.instance("g")).isPresent();
        rig.advance(0.1);
        assertThat(rig.types()).contains("stop_robot");
        assertThat(rig.end("g")).containsEntry("result", "timeout");
    }

    @Test
    void goPointWithoutCoordinatesIsRejected() {
        TestRig rig = rig().run("GO_POINT", "g", "x", 1);
        assertThat((String) rig.rejected().get("reason")).contains("'y'");
    }

    @Test
    void showPointRunsGoPointAsChildThenSaysAndFacesInParallel() {
        TestRig rig = rig().run("SHOW_POINT", "s", "x", 3, "y", 4);
        assertThat(rig.instance("PN1")).hasValueSatisfying(c -> assertThat(c.task().parent()).contains("s"));
        rig.send("navigator_plan", "ok", true).send("autonomous_stopped", "reached", true);
        assertThat(rig.types()).contains("say_text", "face_people");
        rig.send("face_done").send("say_done");
        assertThat(rig.end("s")).containsEntry("status", "ok").containsEntry("result", "ok");
        assertThat(rig.history()).containsSubsequence("started:s", "started:PN1", "ended:PN1", "ended:s");
    }

    @Test
    void showPointReportsErrorWhenTheChildFails() {
        TestRig rig = rig().run("SHOW_POINT", "s", "x", 3, "y", 4)
                .send("navigator_plan", "ok", true).send("autonomous_stopped", "reached", false);
        assertThat(rig.end("s")).containsEntry("result", "error");
        assertThat(rig.logs).anySatisfy(l -> assertThat(l).contains("not_reached"));
    }

    @Test
    void cancellingShowPointCancelsItsChild() {
        TestRig rig = rig().run("SHOW_POINT", "s", "x", 3, "y", 4);
        rig.module.publish(Dispatcher.CANCEL, map("id", "s"), Optional.of("r1/dispatch"));
        assertThat(rig.end("PN1")).containsEntry("status", "cancelled");
        assertThat(rig.end("s")).containsEntry("status", "cancelled");
    }

    @Test
    void patrolLoopsOverItsPointsUntilStopped() {
        TestRig rig = rig().run("PATROL", "p", "points", List.of(map("x", 1, "y", 1), map("x", 2, "y", 2)));
        for (int k = 0; k < 3; k++) {
            rig.send("navigator_plan", "ok", true).send("autonomous_stopped", "reached", true);
        }
        assertThat(rig.ofType("set_goal").stream().map(m -> m.data().get("x"))).containsExactly(1, 2, 1, 2);
        assertThat(rig.instance("p").orElseThrow().vars()).containsEntry("laps", 1);
        rig.send("stop_patrol");
        assertThat(rig.end("p")).containsEntry("status", "ok").containsEntry("result", "stopped");
        assertThat(rig.end("PATROL_GO")).containsEntry("status", "cancelled");
    }
}
