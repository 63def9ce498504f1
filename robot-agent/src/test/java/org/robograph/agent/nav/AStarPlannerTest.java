package org.robograph.agent.nav;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class AStarPlannerTest {

    /** The planner keeps its search arrays between plans; a plan must not see the previous one's cells. */
    @Test
    void planAfterOtherPlansIsTheSameAsTheFirstTime() {
        AStarPlanner planner = new AStarPlanner(OccupancyGrid.of(NavigationTest.twoRooms(), 0.05, 0.28));
        Plan first = planner.plan(new Point(1, 1), new Point(9, 3));
        Plan other = planner.plan(new Point(9, 1), new Point(6, 3.5));
        Plan walled = planner.plan(new Point(1, 2), new Point(5, 0.5));
        Plan again = planner.plan(new Point(1, 1), new Point(9, 3));
        assertThat(first.found()).isTrue();
        assertThat(other.found()).isTrue();
        assertThat(walled.path()).isNotEqualTo(first.path());
        assertThat(again).isEqualTo(first);
        assertThat(new AStarPlanner(OccupancyGrid.of(NavigationTest.twoRooms(), 0.05, 0.28)).plan(new Point(9, 1), new Point(6, 3.5)))
                .isEqualTo(other);
    }
}
