package org.robograph.sim.demo;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.sim.run.SimulatorSupportProvider;

/** The demo's summary from the fleet net's fired transitions and the robots' traffic (fed directly, no broker). */
class FleetMonitorTest {
    private double now;
    private FleetMonitor monitor;

    @BeforeEach
    void monitor() throws Exception {
        monitor = new FleetMonitor(null, SurveillanceScenario.of(SimulatorSupportProvider.world("office"), 3), () -> now);
        pose("r1", 2, 6);
        pose("r2", 9, 6);
        pose("r3", 16, 6);
    }

    private void pose(String robot, double x, double y) {
        monitor.pose(robot, Map.of("x", x, "y", y, "theta", 0.0));
    }

    private void fleetFired(double at, String transition) {
        now = at;
        monitor.status(Map.of("dispatcher", "fleet/dispatch", "kind", "fired", "id", "surveillance", "net", "SURVEILLANCE",
                "transition", transition));
    }

    private void alarm(double at, double x) {
        now = at;
        monitor.alarm(Map.of("x", x, "y", 6.0, "robot", "r2"));
    }

    private void robotStatus(double at, String robot, String kind, String id, String net) {
        now = at;
        Map<String, Object> d = new LinkedHashMap<>(Map.of("dispatcher", robot + "/dispatch", "kind", kind, "id", id, "net", net));
        monitor.status(d);
    }

    @SuppressWarnings("unchecked")
    private List<Map<String, Object>> list(String key) {
        return (List<Map<String, Object>>) monitor.summary().get(key);
    }

    @Test
    void aRobotMovesWhenItsGroundTruthDoes() {
        now = 7;
        pose("r1", 2.01, 6);
        now = 8;
        pose("r2", 9.5, 6);
        assertThat(list("robots")).extracting(r -> r.get("lastMoveAt")).containsExactly(null, 8.0, null);
    }

    @Test
    void anAlarmTakenAtOnceIsNotQueued() {
        alarm(5, 10);
        fleetFired(5, "alarm_r2");
        assertThat(list("alarms")).singleElement().satisfies(a -> {
            assertThat(a.get("assigned")).isEqualTo("r2");
            assertThat(a.get("nearestIdle")).isEqualTo("r2");
            assertThat(a.get("queued")).isEqualTo(false);
        });
    }

    @Test
    void aQueuedAlarmSaysSoAndHowLongItWaited() {
        alarm(5, 10);
        fleetFired(5, "queue_alarm");
        fleetFired(12.5, "serve_r3");
        assertThat(list("alarms")).singleElement().satisfies(a -> {
            assertThat(a.get("queued")).isEqualTo(true);
            assertThat(a.get("assigned")).isEqualTo("r3");
            assertThat(a.get("queuedSeconds")).isEqualTo(7.5);
        });
    }

    @Test
    void aServedAlarmIsTheFirstQueuedOneNotALaterOneTakenAtOnce() {
        alarm(5, 10);
        fleetFired(5, "queue_alarm");
        alarm(6, 3);
        fleetFired(6, "alarm_r1");
        fleetFired(9, "serve_r2");
        assertThat(list("alarms")).extracting(a -> a.get("assigned")).containsExactly("r2", "r1");
    }

    @Test
    void aDroppedAlarmIsMarked() {
        alarm(5, 10);
        fleetFired(5, "drop_alarm");
        assertThat(list("alarms")).singleElement().satisfies(a -> {
            assertThat(a.get("dropped")).isEqualTo(true);
            assertThat(a.get("assigned")).isNull();
        });
    }

    @Test
    void aLostRobotShowsWhoWasNearestWhoTookItsRouteAndWhenItCameBack() {
        monitor.killed("r3", 10);
        fleetFired(40, "gone_idle_r3");
        fleetFired(40, "adopt_r3_by_r2");
        robotStatus(41, "r2", "started", "takeover_r3_by_r2_7", "PATROL");
        fleetFired(70, "back_r3_from_r2");
        robotStatus(70, "r3", "started", "patrol_r3_8", "PATROL");
        fleetFired(70.5, "accepted_r3");
        assertThat(list("lost")).singleElement().satisfies(l -> {
            assertThat(l.get("killedAt")).isEqualTo(10.0);
            assertThat(l.get("noticedAt")).isEqualTo(40.0);
            assertThat(l.get("nearestRemaining")).isEqualTo("r2");
            assertThat(l.get("takenOverBy")).isEqualTo("r2");
            assertThat(l.get("takeoverStartedAt")).isEqualTo(41.0);
            assertThat(l.get("backAt")).isEqualTo(70.0);
            assertThat(l.get("routeGivenBackBy")).isEqualTo("r2");
            assertThat(l.get("ownPatrolRestartedAt")).isEqualTo(70.0);
            assertThat(l.get("reinstatedAt")).isEqualTo(70.5);
        });
        assertThat(monitor.statusLines()).noneMatch(line -> line.contains("LOST"));
    }

    @Test
    void whatALostRobotWasRunningIsNotShownAfterItComesBack() {
        robotStatus(5, "r3", "started", "patrol_r3", "PATROL");
        fleetFired(40, "gone_idle_r3");
        fleetFired(50, "back_r3");
        assertThat(monitor.statusLines()).anyMatch(line -> line.startsWith("r3") && line.contains("idle"))
                .noneMatch(line -> line.startsWith("r3") && line.contains("PATROL"));
    }

    @Test
    void aLostRobotIsShownLostAndIsNotTheNearestIdle() {
        fleetFired(40, "gone_idle_r2");
        alarm(41, 9);
        assertThat(monitor.statusLines()).anyMatch(line -> line.startsWith("r2") && line.contains("LOST"));
        assertThat(list("alarms").get(0).get("nearestIdle")).isEqualTo("r1");
    }

    @Test
    void theAlarmOfARobotLostWhileInvestigatingIsQueuedAgain() {
        alarm(5, 15);
        fleetFired(5, "alarm_r3");
        fleetFired(40, "gone_investigating_r3");
        fleetFired(40, "serve_r2");
        assertThat(list("alarms")).singleElement().satisfies(a -> {
            assertThat(a.get("abandonedBy")).isEqualTo("r3");
            assertThat(a.get("assigned")).isEqualTo("r2");
        });
    }
}
