package org.robograph.sim.fleet;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.robograph.dispatch.runner.EventsFile;
import org.robograph.dispatch.runner.OfflineRunner;
import org.robograph.nets.model.PetriNet;

/** The generated fleet net on the offline runner (virtual time, in-memory bus, scope *). */
class SurveillanceNetTest {
    private static final List<String> ROBOTS = List.of("r1", "r2", "r3");
    private static final ObjectMapper JSON = new ObjectMapper();

    private final List<EventsFile.Line> events = new ArrayList<>();

    private void event(double at, String type, String from, Map<String, Object> data) {
        events.add(new EventsFile.Line(events.size() + 1, at, type, from, Optional.empty(), data));
    }

    private void poses(double at, double x1, double x2, double x3) {
        event(at, "robot_pose", "r1/localize", Map.of("x", x1, "y", 6.0, "theta", 0.0));
        event(at, "robot_pose", "r2/localize", Map.of("x", x2, "y", 6.0, "theta", 0.0));
        event(at, "robot_pose", "r3/localize", Map.of("x", x3, "y", 6.0, "theta", 0.0));
    }

    private double lostAfter = 1000;

    private Map<String, Object> args() {
        return Map.of("lost_after", lostAfter, "takeover", Map.of("r2", List.of(Map.of("x", 3, "y", 3), Map.of("x", 2, "y", 2))),"routes", Map.of("r1", List.of(Map.of("x", 1, "y", 1)), "r2", List.of(Map.of("x", 2, "y", 2)),
                        "r3", List.of(Map.of("x", 3, "y", 3))),
                "dock_x", 1, "dock_y", 6, "dock_below", Map.of("r1", 20, "r2", 20, "r3", 20),
                "charge_to", Map.of("r1", 80, "r2", 80, "r3", 80));
    }

    /** The Run_Petri_Net requests the net published: "to net" strings, in order. */
    private List<String> runs() throws Exception {
        PetriNet net = SurveillanceNet.forRobots(ROBOTS);
        StringWriter trace = new StringWriter();
        new OfflineRunner(net, args(), FleetNets.withLibrary(), events, Optional.of(60.0), "*").run(Optional.of(trace));
        List<String> runs = new ArrayList<>();
        for (String line : trace.toString().split("\n")) {
            Map<?, ?> m = JSON.readValue(line, Map.class);
            if ("published".equals(m.get("kind")) && "Run_Petri_Net".equals(m.get("type"))) {
                Map<?, ?> data = (Map<?, ?>) m.get("data");
                runs.add(m.get("to") + " " + data.get("net"));
            }
            assertThat(m.get("kind")).as(line).isNotEqualTo("ended");
        }
        return runs;
    }

    @Test
    void everyRobotIsSentItsPatrolAtStart() throws Exception {
        assertThat(runs()).containsExactly("r1/dispatch PATROL", "r2/dispatch PATROL", "r3/dispatch PATROL");
    }

    @Test
    void anAlarmGoesToTheNearestIdleRobotOnly() throws Exception {
        poses(1, 2, 9, 16);
        event(2, "intrusion_alarm", "fleet/detector", Map.of("x", 12.0, "y", 6.0));
        assertThat(runs()).endsWith("r2/dispatch INVESTIGATE").filteredOn(r -> r.endsWith("INVESTIGATE")).hasSize(1);
    }

    @Test
    void aBusyRobotIsSkippedUntilItReportsDone() throws Exception {
        poses(1, 2, 9, 16);
        event(2, "intrusion_alarm", "fleet/detector", Map.of("x", 10.0, "y", 6.0));
        event(3, "intrusion_alarm", "fleet/detector", Map.of("x", 10.0, "y", 6.0));
        event(4, "investigation_done", "r2/dispatch", Map.of("x", 10.0, "y", 6.0, "result", "reached"));
        event(5, "intrusion_alarm", "fleet/detector", Map.of("x", 10.0, "y", 6.0));
        assertThat(runs()).filteredOn(r -> r.endsWith("INVESTIGATE"))
                .containsExactly("r2/dispatch INVESTIGATE", "r3/dispatch INVESTIGATE", "r2/dispatch INVESTIGATE");
    }

    @Test
    void aRobotWithoutAPoseIsNeverChosen() throws Exception {
        event(1, "robot_pose", "r3/localize", Map.of("x", 16.0, "y", 6.0, "theta", 0.0));
        event(2, "intrusion_alarm", "fleet/detector", Map.of("x", 2.0, "y", 6.0));
        assertThat(runs()).filteredOn(r -> r.endsWith("INVESTIGATE")).containsExactly("r3/dispatch INVESTIGATE");
    }

    @Test
    void aLowBatterySendsTheIdleRobotToDockOnce() throws Exception {
        event(1, "battery", "r1/battery", Map.of("percent", 50, "voltage", 24.0, "charging", false));
        event(2, "battery", "r1/battery", Map.of("percent", 19, "voltage", 23.0, "charging", false));
        event(3, "battery", "r1/battery", Map.of("percent", 18, "voltage", 23.0, "charging", false));
        assertThat(runs()).filteredOn(r -> r.endsWith("DOCK")).containsExactly("r1/dispatch DOCK");
    }

    @Test
    void aDockingRobotIsNotSentToAnAlarm() throws Exception {
        poses(1, 8, 2, 16);
        event(2, "battery", "r1/battery", Map.of("percent", 10, "voltage", 23.0, "charging", false));
        event(3, "intrusion_alarm", "fleet/detector", Map.of("x", 8.0, "y", 6.0));
        assertThat(runs()).filteredOn(r -> r.endsWith("INVESTIGATE")).containsExactly("r2/dispatch INVESTIGATE");
    }

    @Test
    void aSilentRobotIsLostAndTheNextOneTakesOverItsRoute() throws Exception {
        lostAfter = 5;
        for (int t = 1; t <= 60; t++) {
            event(t, "battery", "r1/battery", Map.of("percent", 50, "voltage", 24.0, "charging", false));
            event(t, "battery", "r3/battery", Map.of("percent", 50, "voltage", 24.0, "charging", false));
        }
        event(1, "battery", "r2/battery", Map.of("percent", 50, "voltage", 24.0, "charging", false));
        poses(1, 2, 9, 16);
        event(12, "intrusion_alarm", "fleet/detector", Map.of("x", 10.0, "y", 6.0));
        assertThat(runs()).containsExactly("r1/dispatch PATROL", "r2/dispatch PATROL", "r3/dispatch PATROL",
                "r3/dispatch PATROL", "r3/dispatch INVESTIGATE");
    }

    @Test
    void theLibraryCopyIsTheNetGeneratedForThreeRobots() {
        assertThat(SurveillanceNet.forRobots(ROBOTS).places()).hasSize(1 + 2 + 3 * 6);
    }
}
