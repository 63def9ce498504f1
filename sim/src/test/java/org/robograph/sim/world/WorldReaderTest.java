package org.robograph.sim.world;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.file.Path;
import org.junit.jupiter.api.Test;

class WorldReaderTest {
    private final WorldReader reader = new WorldReader();

    @Test
    void officeHasRoomsLinkedByDoorsSlightlyWiderThanTheRobot() throws Exception {
        World office = reader.readResource("worlds/office.yaml");
        assertThat(office.doors()).hasSizeGreaterThanOrEqualTo(7).allSatisfy(d -> assertThat(d.width()).isEqualTo(0.7));
        assertThat(office.points(NamedPoint.Kind.PATROL)).hasSizeGreaterThanOrEqualTo(7);
        assertThat(office.points(NamedPoint.Kind.DOCK)).hasSize(1);
        assertThat(office.actors()).extracting(ScriptedActor::kind).contains(ScriptedActor.Kind.PERSON, ScriptedActor.Kind.INTRUDER);
    }

    @Test
    void exhibitionHasAtLeastFiveStandsAndADock() throws Exception {
        World hall = reader.readResource("worlds/exhibition.yaml");
        assertThat(hall.points(NamedPoint.Kind.STAND)).hasSizeGreaterThanOrEqualTo(5);
        assertThat(hall.point("dock")).isPresent();
    }

    @Test
    void shippedWorldFilesMatchTheClassPathCopies() throws Exception {
        assertThat(reader.read(Path.of("worlds/office.yaml"))).isEqualTo(reader.readResource("worlds/office.yaml"));
    }

    @Test
    void everyNamedPointHasRoomForTheRobot() throws Exception {
        for (String w : new String[] {"worlds/office.yaml", "worlds/exhibition.yaml"}) {
            World world = reader.readResource(w);
            assertThat(world.points()).allSatisfy(p -> assertThat(world.clearance(p.position())).as(p.name()).isGreaterThan(0.3));
        }
    }

    @Test
    void doorIsCutOutOfItsWall() throws Exception {
        World w = reader.readString("""
                name: t
                size: [10, 10]
                walls:
                  - segment: [[0, 5], [10, 5]]
                doors:
                  - {name: d, at: [4, 5], width: 0.7}
                """, "t.yaml");
        assertThat(w.walls()).containsExactly(
                new Segment(new Vec2(0, 5), new Vec2(3.65, 5)), new Segment(new Vec2(4.35, 5), new Vec2(10, 5)));
        assertThat(w.door("d").orElseThrow().direction()).isEqualTo(new Vec2(1, 0));
    }

    @Test
    void rectBecomesFourWalls() throws Exception {
        World w = reader.readString("name: t\nsize: [5, 5]\nwalls:\n  - rect: [[1, 1], [2, 3]]\n", "t.yaml");
        assertThat(w.walls()).hasSize(4);
        assertThat(w.clearance(new Vec2(1.5, 2))).isEqualTo(0.5);
    }

    @Test
    void unknownKeyIsRefusedWithItsLine() {
        assertThatThrownBy(() -> reader.readString("""
                name: t
                size: [10, 10]
                points:
                  - name: p
                    at: [1, 1]
                    colour: red
                """, "t.yaml"))
                .isInstanceOfSatisfying(WorldFormatException.class, e -> assertThat(e.line()).isEqualTo(6))
                .hasMessageStartingWith("t.yaml:6: unknown key 'colour' in a point");
    }

    @Test
    void waypointTimesMustIncreaseAndTheErrorNamesTheLine() {
        assertThatThrownBy(() -> reader.readString("""
                name: t
                size: [10, 10]
                people:
                  - name: p
                    path:
                      - {t: 5, at: [1, 1]}
                      - {t: 2, at: [2, 2]}
                """, "t.yaml"))
                .hasMessage("t.yaml:7: person 'p': waypoint time 2.0 s is not after the previous one (5.0 s)");
    }

    @Test
    void doorOnNoWallIsRefused() {
        assertThatThrownBy(() -> reader.readString("""
                name: t
                size: [10, 10]
                walls:
                  - segment: [[0, 5], [10, 5]]
                doors:
                  - {name: d, at: [4, 6], width: 0.7}
                """, "t.yaml"))
                .hasMessage("t.yaml:6: door 'd' at (4.0, 6.0) lies on no wall");
    }

    @Test
    void pointOutsideTheWorldIsRefused() {
        assertThatThrownBy(() -> reader.readString("name: t\nsize: [10, 10]\npoints:\n  - {name: p, at: [11, 1]}\n", "t.yaml"))
                .hasMessage("t.yaml:4: point 'p' (11.0, 1.0) is outside the world (0, 0)-(10.0, 10.0)");
    }

    @Test
    void coordinateWithThreeNumbersIsRefused() {
        assertThatThrownBy(() -> reader.readString("name: t\nsize: [10, 10]\npoints:\n  - {name: p, at: [1, 1, 1]}\n", "t.yaml"))
                .hasMessage("t.yaml:4: point 'at' must be [x, y], got 3 numbers");
    }

    @Test
    void unknownPointKindIsRefused() {
        assertThatThrownBy(() -> reader.readString("name: t\nsize: [10, 10]\npoints:\n  - {name: p, kind: sofa, at: [1, 1]}\n", "t.yaml"))
                .hasMessageContaining("t.yaml:4: point 'p' has unknown kind 'sofa'");
    }

    @Test
    void duplicateNamesAreRefused() {
        assertThatThrownBy(() -> reader.readString(
                "name: t\nsize: [10, 10]\npoints:\n  - {name: p, at: [1, 1]}\n  - {name: p, at: [2, 2]}\n", "t.yaml"))
                .hasMessage("t.yaml:5: duplicate name 'p'");
    }

    @Test
    void brokenYamlSyntaxNamesTheLine() {
        assertThatThrownBy(() -> reader.readString("name: t\nsize: [10, 10\nwalls: []\n", "t.yaml"))
                .isInstanceOfSatisfying(WorldFormatException.class, e -> assertThat(e.line()).isGreaterThan(1))
                .hasMessageStartingWith("t.yaml:");
    }

    @Test
    void wrongTypeNamesTheLine() {
        assertThatThrownBy(() -> reader.readString("name: t\nsize: [10, 10]\ndoors:\n  - {name: d, at: [1, 1], width: wide}\n", "t.yaml"))
                .hasMessageStartingWith("t.yaml:4:");
    }
}
