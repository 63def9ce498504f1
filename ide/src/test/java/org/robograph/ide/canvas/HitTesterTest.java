package org.robograph.ide.canvas;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.Edits;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.ide.editor.document.TransitionNode;
import org.robograph.ide.editor.document.UndoStack;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Position;

class HitTesterTest {
    private final HitTester hits = new HitTester();

    private static NetDocument doc() {
        NetDocument doc = new NetDocument("N");
        new UndoStack(doc).execute(Edits.add("setup",
                List.of(PlaceNode.at("p", 100, 100), TransitionNode.at("t", 100, 200)),
                List.of(new ArcEdge(java.util.Optional.empty(), "p", "t", ArcKind.NORMAL,
                        List.of(new Position(200, 150))))));
        return doc;
    }

    @Test
    void pointInsideThePlaceCircleHitsThePlace() {
        assertThat(hits.hit(doc(), 110, 110, 0)).contains(ElementKey.place("p"));
    }

    @Test
    void cornerOfThePlaceBoxMissesTheCircle() {
        assertThat(hits.hit(doc(), 100 + 15, 100 + 15, 0)).isEmpty();
    }

    @Test
    void transitionIsAWideFlatBar() {
        assertThat(hits.hit(doc(), 120, 202, 0)).contains(ElementKey.transition("t"));
        assertThat(hits.hit(doc(), 100, 210, 0)).isEmpty();
    }

    @Test
    void arcIsHitAlongItsBentRoute() {
        assertThat(hits.hit(doc(), 150, 125, 3)).contains(ElementKey.arc("p", "t"));
        assertThat(hits.hit(doc(), 100, 150, 3)).as("the straight line is not the route").isEmpty();
    }

    @Test
    void bendPointIsFound() {
        ArcEdge arc = doc().arc("p", "t").orElseThrow();
        assertThat(hits.bendPointAt(arc, 201, 151, 2)).hasValue(0);
    }

    @Test
    void boxSelectsNodesByCentreAndArcsBetweenThem() {
        assertThat(hits.inBox(doc(), 50, 50, 150, 150)).containsExactly(ElementKey.place("p"));
        assertThat(hits.inBox(doc(), 0, 0, 300, 300)).containsExactlyInAnyOrder(ElementKey.place("p"),
                ElementKey.transition("t"), ElementKey.arc("p", "t"));
    }

    @Test
    void snapRoundsToTheNearestGridLine() {
        assertThat(Grid.snap(14)).isEqualTo(10);
        assertThat(Grid.snap(15)).isEqualTo(20);
        assertThat(Grid.snap(-26)).isEqualTo(-30);
    }
}
