package org.robograph.sim.demo;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.robograph.sim.run.SimulatorSupportProvider;
import org.robograph.sim.world.NamedPoint;
import org.robograph.sim.world.ScriptedActor;
import org.robograph.sim.world.World;

class ScenarioTest {

    @Test
    void surveillanceSplitsThePatrolPointsIntoOneRoutePerRobot() throws Exception {
        World office = SimulatorSupportProvider.world("office");
        SurveillanceScenario s = SurveillanceScenario.of(office, 3);
        assertThat(s.robots()).containsExactly("r1", "r2", "r3");
        assertThat(s.routes().values().stream().mapToInt(List::size).sum())
                .isEqualTo(office.points(NamedPoint.Kind.PATROL).size());
        assertThat(s.routes().get("r2")).extracting(NamedPoint::name).containsExactly("room_f", "room_b", "room_c");
        assertThat(s.starts().get("r2").y()).isEqualTo(6.0);
        assertThat(s.fleetNet().name()).isEqualTo("SURVEILLANCE");
        assertThat(((Map<?, ?>) s.fleetArgs().get("routes")).keySet()).hasToString("[r1, r2, r3]");
    }

    @Test
    void surveillanceOffersEveryHeirTheLostRobotsRouteAfterItsOwn() throws Exception {
        SurveillanceScenario s = SurveillanceScenario.of(SimulatorSupportProvider.world("office"), 3, 12);
        Map<?, ?> routes = (Map<?, ?>) s.fleetArgs().get("routes");
        Map<?, ?> takeover = (Map<?, ?>) s.fleetArgs().get("takeover");
        List<Object> expected = new java.util.ArrayList<>((List<?>) routes.get("r2"));
        expected.addAll((List<?>) routes.get("r3"));
        assertThat(((Map<?, ?>) takeover.get("r3")).keySet()).hasToString("[r1, r2]");
        assertThat(((Map<?, ?>) takeover.get("r3")).get("r2")).isEqualTo(expected);
        assertThat(s.fleetArgs().get("lost_after")).isEqualTo(12.0);
    }

    @Test
    void surveillanceBringsTheIntruderForward() throws Exception {
        World office = SimulatorSupportProvider.world("office");
        ScriptedActor intruder = SurveillanceScenario.of(office, 3).world().actors().stream()
                .filter(a -> a.kind() == ScriptedActor.Kind.INTRUDER).findFirst().orElseThrow();
        assertThat(intruder.path().get(1).time()).isEqualTo(SurveillanceScenario.INTRUDER_AT);
    }

    @Test
    void tourShowsEveryStandWithTheFirstRobot() throws Exception {
        World hall = SimulatorSupportProvider.world("exhibition");
        TourScenario t = TourScenario.of(hall, 1);
        assertThat(t.routes().get("r1")).hasSameSizeAs(hall.points(NamedPoint.Kind.STAND));
        assertThat((List<?>) t.fleetArgs().get("stands")).hasSize(hall.points(NamedPoint.Kind.STAND).size());
        assertThat(t.endsWithFleetTask()).isTrue();
    }
}
