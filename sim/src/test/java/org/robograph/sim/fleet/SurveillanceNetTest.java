package org.robograph.sim.fleet;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.StringWriter;
import java.util.ArrayList;
import java.util.LinkedHashMap;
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
    private static final Map<String, Object> ROUTES = Map.of("r1", List.of(point(1, 1)), "r2", List.of(point(2, 2)),
            "r3", List.of(point(3, 3)));

    private final List<EventsFile.Line> events = new ArrayList<>();
    private double lostAfter = 1000;

    private static Map<String, Object> point(double x, double y) {
        Map<String, Object> p = new LinkedHashMap<>();
        p.put("x", x);
        p.put("y", y);
        return p;
    }

    private void event(double at, String type, String from, Map<String, Object> data) {
        events.add(new EventsFile.Line(events.size() + 1, at, type, from, Optional.empty(), data));
    }

    private void poses(double at, double x1, double x2, double x3) {
        event(at, "robot_pose", "r1/localize", Map.of("x", x1, "y", 6.0, "theta", 0.0));
        event(at, "robot_pose", "r2/localize", Map.of("x", x2, "y", 6.0, "theta", 0.0));
        event(at, "robot_pose", "r3/localize", Map.of("x", x3, "y", 6.0, "theta", 0.0));
    }

    private void alarm(double at, double x) {
        event(at, "intrusion_alarm", "fleet/detector", Map.of("x", x, "y", 6.0));
    }

    private void done(double at, String robot) {
        event(at, "investigation_done", robot + "/dispatch", Map.of("x", 0.0, "y", 0.0, "result", "reached"));
    }

    /** A battery message from {@code robot} every second of [from, to]. */
    private void heartbeats(String robot, int from, int to) {
        for (int t = from; t <= to; t++) {
            event(t, "battery", robot + "/battery", Map.of("percent", 50, "voltage", 24.0, "charging", false));
        }
    }

    private Map<String, Object> args() {
        // takeover.LOST.HEIR: the heir's route followed by the lost robot's
        Map<String, Object> takeover = new LinkedHashMap<>();
        for (String lost : ROBOTS) {
            Map<String, Object> byHeir = new LinkedHashMap<>();
            for (String heir : ROBOTS) {
                if (!heir.equals(lost)) {
                    byHeir.put(heir, List.of(((List<?>) ROUTES.get(heir)).get(0), ((List<?>) ROUTES.get(lost)).get(0)));
                }
            }
            takeover.put(lost, byHeir);
        }
        return Map.of("lost_after", lostAfter, "takeover", takeover, "routes", ROUTES,
                "dock_x", 1, "dock_y", 6, "dock_below", Map.of("r1", 20, "r2", 20, "r3", 20),
                "charge_to", Map.of("r1", 80, "r2", 80, "r3", 80));
    }

    /** The trace lines of a run of 60 virtual seconds; the fleet net never ends. */
    private List<Map<String, Object>> trace() throws Exception {
        PetriNet net = SurveillanceNet.forRobots(ROBOTS);
        StringWriter trace = new StringWriter();
        new OfflineRunner(net, args(), FleetNets.withLibrary(), events, Optional.of(60.0), "*").run(Optional.of(trace));
        List<Map<String, Object>> lines = new ArrayList<>();
        for (String line : trace.toString().split("\n")) {
            @SuppressWarnings("unchecked")
            Map<String, Object> m = JSON.readValue(line, Map.class);
            assertThat(m.get("kind")).as(line).isNotEqualTo("ended");
            lines.add(m);
        }
        return lines;
    }

    /** The requests the net published, in order: "TO NET" for a run, "TO cancel ID" for a cancel. */
    private List<String> requests() throws Exception {
        List<String> out = new ArrayList<>();
        for (Map<String, Object> m : trace()) {
            if (!"published".equals(m.get("kind"))) {
                continue;
            }
            Map<?, ?> data = (Map<?, ?>) m.get("data");
            if ("Run_Petri_Net".equals(m.get("type"))) {
                out.add(m.get("to") + " " + data.get("net"));
            } else if ("Cancel_Petri_Net".equals(m.get("type"))) {
                out.add(m.get("to") + " cancel " + data.get("id"));
            }
        }
        return out;
    }

    private List<String> runs() throws Exception {
        return requests().stream().filter(r -> !r.contains(" cancel ")).toList();
    }

    /** The INVESTIGATEs sent, as "TO X". */
    private List<String> investigations() throws Exception {
        return runsOf("INVESTIGATE", a -> String.valueOf(((Number) a.get("x")).doubleValue()));
    }

    /** The PATROLs sent, as "TO ID POINTS". */
    private List<String> patrols() throws Exception {
        List<String> out = new ArrayList<>();
        for (Map<String, Object> m : trace()) {
            Map<?, ?> data = (Map<?, ?>) m.get("data");
            if ("published".equals(m.get("kind")) && "Run_Petri_Net".equals(m.get("type")) && "PATROL".equals(data.get("net"))) {
                out.add(m.get("to") + " " + data.get("id") + " " + ((Map<?, ?>) data.get("args")).get("points"));
            }
        }
        return out;
    }

    private List<String> runsOf(String net, java.util.function.Function<Map<?, ?>, String> args) throws Exception {
        List<String> out = new ArrayList<>();
        for (Map<String, Object> m : trace()) {
            Map<?, ?> data = (Map<?, ?>) m.get("data");
            if ("published".equals(m.get("kind")) && "Run_Petri_Net".equals(m.get("type")) && net.equals(data.get("net"))) {
                out.add(m.get("to") + " " + args.apply((Map<?, ?>) data.get("args")));
            }
        }
        return out;
    }

    private List<String> fired() throws Exception {
        return trace().stream().filter(m -> "fired".equals(m.get("kind"))).map(m -> String.valueOf(m.get("transition"))).toList();
    }

    @Test
    void everyRobotIsSentItsPatrolAtStart() throws Exception {
        assertThat(runs()).containsExactly("r1/dispatch PATROL", "r2/dispatch PATROL", "r3/dispatch PATROL");
    }

    @Test
    void anAlarmGoesToTheNearestIdleRobotOnly() throws Exception {
        poses(1, 2, 9, 16);
        alarm(2, 12);
        assertThat(runs()).endsWith("r2/dispatch INVESTIGATE").filteredOn(r -> r.endsWith("INVESTIGATE")).hasSize(1);
    }

    @Test
    void aBusyRobotIsSkippedUntilItReportsDone() throws Exception {
        poses(1, 2, 9, 16);
        alarm(2, 10);
        alarm(3, 10);
        done(4, "r2");
        alarm(5, 10);
        assertThat(investigations()).containsExactly("r2/dispatch 10.0", "r3/dispatch 10.0", "r2/dispatch 10.0");
    }

    @Test
    void anAlarmWhileNoRobotIsIdleWaitsForTheFirstRobotThatIsIdle() throws Exception {
        poses(1, 2, 9, 16);
        alarm(2, 2);
        alarm(3, 9);
        alarm(4, 16);
        alarm(5, 3);
        done(10, "r3");
        assertThat(investigations()).containsExactly("r1/dispatch 2.0", "r2/dispatch 9.0", "r3/dispatch 16.0",
                "r3/dispatch 3.0");
        assertThat(fired()).contains("queue_alarm", "serve_r3").doesNotContain("drop_alarm");
    }

    @Test
    void queuedAlarmsAreHandledInTheOrderTheyCame() throws Exception {
        poses(1, 2, 9, 16);
        alarm(2, 2);
        alarm(3, 9);
        alarm(4, 16);
        alarm(5, 15);
        alarm(6, 1);
        done(10, "r1");
        done(11, "r3");
        assertThat(investigations()).endsWith("r1/dispatch 15.0", "r3/dispatch 1.0");
    }

    @Test
    void aQueuedAlarmGoesToTheFirstRobotBackFromDocking() throws Exception {
        poses(1, 2, 9, 16);
        for (String r : ROBOTS) {
            event(2, "battery", r + "/battery", Map.of("percent", 10, "voltage", 23.0, "charging", false));
        }
        alarm(3, 10);
        event(20, "End_Petri_Net", "r3/dispatch", Map.of("id", "dock_r3_3", "net", "DOCK", "status", "ok", "result", "charged"));
        assertThat(investigations()).containsExactly("r3/dispatch 10.0");
        assertThat(fired()).containsSubsequence("queue_alarm", "docked_r3", "serve_r3");
    }

    @Test
    void aFullQueueDropsTheAlarmAndCountsIt() throws Exception {
        poses(1, 2, 9, 16);
        for (int i = 0; i < 3 + SurveillanceNet.QUEUE + 1; i++) {
            alarm(2 + i, i);
        }
        List<String> fired = fired();
        assertThat(fired).filteredOn("queue_alarm"::equals).hasSize(SurveillanceNet.QUEUE);
        assertThat(fired).filteredOn("drop_alarm"::equals).hasSize(1);
    }

    @Test
    void aRobotWithoutAPoseIsNeverChosen() throws Exception {
        event(1, "robot_pose", "r3/localize", Map.of("x", 16.0, "y", 6.0, "theta", 0.0));
        alarm(2, 2);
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
        alarm(3, 8);
        assertThat(runs()).filteredOn(r -> r.endsWith("INVESTIGATE")).containsExactly("r2/dispatch INVESTIGATE");
    }

    @Test
    void aSilentRobotsRouteGoesToTheNearestRemainingRobotNotTheNextOne() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        heartbeats("r1", 1, 60);
        heartbeats("r2", 1, 60);
        heartbeats("r3", 1, 3);
        assertThat(requests()).containsExactly("r1/dispatch PATROL", "r2/dispatch PATROL", "r3/dispatch PATROL",
                "r2/dispatch cancel patrol_r2", "r2/dispatch PATROL");
        assertThat(patrols().get(3)).startsWith("r2/dispatch takeover_r3_by_r2_")
                .endsWith("[{x=2.0, y=2.0}, {x=3.0, y=3.0}]");
    }

    @Test
    void aLostRobotIsNeverSentToAnAlarm() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        heartbeats("r1", 1, 60);
        heartbeats("r2", 1, 60);
        heartbeats("r3", 1, 3);
        alarm(12, 16);
        assertThat(investigations()).containsExactly("r2/dispatch 16.0");
    }

    @Test
    void aRobotNeverHeardDoesNotTakeOverARoute() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        heartbeats("r1", 1, 60);
        heartbeats("r3", 1, 3);
        assertThat(requests()).endsWith("r1/dispatch cancel patrol_r1", "r1/dispatch PATROL");
    }

    @Test
    void anAlarmOfARobotLostWhileInvestigatingGoesToAnotherRobot() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        alarm(2, 15);
        heartbeats("r1", 1, 60);
        heartbeats("r2", 1, 60);
        heartbeats("r3", 1, 3);
        assertThat(investigations()).containsExactly("r3/dispatch 15.0", "r2/dispatch 15.0");
        assertThat(fired()).contains("gone_investigating_r3", "serve_r2");
    }

    @Test
    void aRobotHeardAgainIsReinstatedAndGetsItsRouteBack() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        heartbeats("r1", 1, 60);
        heartbeats("r2", 1, 60);
        heartbeats("r3", 1, 3);
        heartbeats("r3", 20, 60);
        event(21, "Petri_Net_Accepted", "r3/dispatch", Map.of("id", "patrol_r3_2", "queued", 0));
        alarm(30, 16);
        List<String> patrols = patrols();
        assertThat(patrols).hasSize(6);
        assertThat(patrols.get(4)).startsWith("r3/dispatch patrol_r3_").endsWith("[{x=3.0, y=3.0}]");
        assertThat(patrols.get(5)).startsWith("r2/dispatch patrol_r2_").endsWith("[{x=2.0, y=2.0}]");
        assertThat(requests()).contains("r2/dispatch cancel " + patrols.get(3).split(" ")[1], "r3/dispatch cancel patrol_r3");
        assertThat(fired()).containsSubsequence("back_r3_from_r2", "accepted_r3");
        assertThat(investigations()).containsExactly("r3/dispatch 16.0");
    }

    @Test
    void aReturningRobotsPatrolIsSentAgainUntilItsDispatcherAcceptsItAndItGetsNoAlarmBefore() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        heartbeats("r1", 1, 60);
        heartbeats("r2", 1, 60);
        heartbeats("r3", 1, 3);
        heartbeats("r3", 20, 60);
        alarm(30, 16);
        event(33, "Petri_Net_Accepted", "r3/dispatch", Map.of("id", "patrol_r3_2", "queued", 0));
        List<String> patrols = patrols();
        // sent at 20, again at 25 and 30; none after it was accepted at 33
        assertThat(patrols).filteredOn(p -> p.startsWith("r3/dispatch patrol_r3_2 ")).hasSize(3);
        assertThat(investigations()).containsExactly("r2/dispatch 16.0");
    }

    @Test
    void aReturningRobotSilentAgainIsLostAgain() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        heartbeats("r1", 1, 60);
        heartbeats("r2", 1, 60);
        heartbeats("r3", 1, 3);
        heartbeats("r3", 20, 21);
        assertThat(fired()).containsSubsequence("gone_idle_r3", "adopt_r3_by_r2", "back_r3_from_r2", "gone_returning_r3",
                "adopt_r3_by_r2");
    }

    @Test
    void aRouteCarriedByARobotThatIsLostGoesToTheNextNearest() throws Exception {
        lostAfter = 5;
        poses(1, 2, 12, 16);
        heartbeats("r1", 1, 60);
        heartbeats("r2", 1, 8);
        heartbeats("r3", 1, 3);
        List<String> fired = fired();
        assertThat(fired).containsSubsequence("gone_idle_r3", "adopt_r3_by_r2", "gone_idle_r2", "release_r3_by_r2");
        assertThat(fired).containsOnlyOnce("adopt_r2_by_r1").doesNotContain("adopt_r3_by_r1");
    }

    @Test
    void theLibraryCopyIsTheNetGeneratedForThreeRobots() {
        assertThat(SurveillanceNet.forRobots(ROBOTS).places()).hasSize(1 + 2 + 3 * 9);
    }
}
