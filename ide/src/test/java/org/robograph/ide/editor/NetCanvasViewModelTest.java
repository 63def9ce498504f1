package org.robograph.ide.editor;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.UndoStack;
import org.robograph.nets.model.ArcKind;

/** The canvas view model driven with screen coordinates, as the view would; the viewport is 1:1. */
class NetCanvasViewModelTest {
    NetCanvasViewModel vm;
    UndoStack stack;

    @BeforeEach
    void setUp() {
        vm = new NetCanvasViewModel();
        stack = new UndoStack(new NetDocument("N"));
        vm.stackProperty().set(stack);
    }

    void click(double x, double y) {
        vm.press(x, y, false, false, 1);
        vm.release(x, y, false);
    }

    void dragFromTo(double x1, double y1, double x2, double y2) {
        vm.press(x1, y1, false, false, 1);
        vm.drag((x1 + x2) / 2, (y1 + y2) / 2);
        vm.drag(x2, y2);
        vm.release(x2, y2, false);
    }

    NetDocument doc() {
        return stack.document();
    }

    @Test
    void placeToolCreatesSnappedPlaces() {
        vm.toolProperty().set(Tool.PLACE);
        click(103, 58);
        assertThat(doc().places()).singleElement().satisfies(p -> {
            assertThat(p.x()).isEqualTo(100);
            assertThat(p.y()).isEqualTo(60);
        });
        assertThat(vm.selection()).containsExactly(ElementKey.place("p1"));
    }

    @Test
    void dragMovesTheSelectionAsOneUndoableEdit() {
        vm.toolProperty().set(Tool.PLACE);
        click(100, 100);
        vm.toolProperty().set(Tool.TRANSITION);
        click(300, 100);
        vm.toolProperty().set(Tool.SELECT);
        vm.selectAll();

        dragFromTo(100, 100, 147, 163);

        assertThat(doc().node("p1").orElseThrow().x()).isEqualTo(150);
        assertThat(doc().node("t1").orElseThrow().y()).isEqualTo(160);
        stack.undo();
        assertThat(doc().node("t1").orElseThrow().x()).isEqualTo(300);
        assertThat(stack.canUndo()).isTrue();
    }

    @Test
    void boxSelectsWhatItEncloses() {
        vm.toolProperty().set(Tool.PLACE);
        click(100, 100);
        click(200, 100);
        click(400, 400);
        vm.toolProperty().set(Tool.SELECT);
        dragFromTo(50, 50, 250, 150);
        assertThat(vm.selection()).containsExactlyInAnyOrder(ElementKey.place("p1"), ElementKey.place("p2"));
    }

    @Test
    void shiftClickTogglesMembership() {
        vm.toolProperty().set(Tool.PLACE);
        click(100, 100);
        click(200, 100);
        vm.toolProperty().set(Tool.SELECT);
        click(100, 100);
        vm.press(200, 100, false, true, 1);
        vm.release(200, 100, true);
        assertThat(vm.selection()).hasSize(2);
        vm.press(100, 100, false, true, 1);
        vm.release(100, 100, true);
        assertThat(vm.selection()).containsExactly(ElementKey.place("p2"));
    }

    @Test
    void arcToolJoinsPlaceAndTransitionOnly() {
        vm.toolProperty().set(Tool.PLACE);
        click(100, 100);
        click(100, 300);
        vm.toolProperty().set(Tool.TRANSITION);
        click(100, 200);
        vm.toolProperty().set(Tool.ARC);
        dragFromTo(100, 100, 100, 300);
        assertThat(doc().arcs()).isEmpty();
        assertThat(vm.statusProperty().get()).contains("place and a transition");
        dragFromTo(100, 100, 105, 201);
        vm.toolProperty().set(Tool.INHIBITOR_ARC);
        dragFromTo(100, 300, 100, 200);
        assertThat(doc().arcs()).extracting(a -> a.label() + ":" + a.kind())
                .containsExactly("p1->t1:NORMAL", "p2->t1:INHIBITOR");
    }

    @Test
    void doubleClickOnAnArcAddsABendPointThatCanBeDragged() {
        vm.toolProperty().set(Tool.PLACE);
        click(100, 100);
        vm.toolProperty().set(Tool.TRANSITION);
        click(100, 300);
        vm.connect("p1", "t1", ArcKind.NORMAL);
        vm.toolProperty().set(Tool.SELECT);
        vm.press(100, 200, false, false, 2);
        vm.release(100, 200, false);
        assertThat(doc().arcs().get(0).points()).hasSize(1);
        dragFromTo(100, 200, 180, 200);
        assertThat(doc().arcs().get(0).points().get(0).x()).isEqualTo(180);
        stack.undo();
        assertThat(doc().arcs().get(0).points().get(0).x()).isEqualTo(100);
    }

    @Test
    void copyPasteDuplicatesNodesAndTheirArcsWithFreshIds() {
        vm.toolProperty().set(Tool.PLACE);
        click(100, 100);
        vm.toolProperty().set(Tool.TRANSITION);
        click(100, 200);
        vm.connect("p1", "t1", ArcKind.READ);
        vm.selectAll();
        vm.copy();
        vm.paste();
        assertThat(doc().places()).extracting(p -> p.id()).containsExactly("p1", "p1_1");
        assertThat(doc().arcs()).extracting(a -> a.label()).containsExactly("p1->t1", "p1_1->t1_1");
        stack.undo();
        assertThat(doc().size()).isEqualTo(2);
    }

    @Test
    void deleteRemovesSelectionAndTouchingArcs() {
        vm.toolProperty().set(Tool.PLACE);
        click(100, 100);
        vm.toolProperty().set(Tool.TRANSITION);
        click(100, 200);
        vm.connect("p1", "t1", ArcKind.NORMAL);
        vm.select(ElementKey.place("p1"));
        vm.deleteSelection();
        assertThat(doc().arcs()).isEmpty();
        assertThat(doc().places()).isEmpty();
        stack.undo();
        assertThat(doc().arcs()).hasSize(1);
    }

    @Test
    void wheelZoomKeepsThePointUnderTheMouse() {
        double wx = vm.viewport().toWorldX(300);
        vm.scroll(300, 200, 400);
        assertThat(vm.viewport().scale()).isGreaterThan(1);
        assertThat(vm.viewport().toWorldX(300)).isCloseTo(wx, org.assertj.core.data.Offset.offset(1e-9));
    }

    @Test
    void secondaryDragPans() {
        vm.press(10, 10, true, false, 1);
        vm.drag(60, 30);
        vm.release(60, 30, false);
        assertThat(vm.viewport().tx()).isEqualTo(50);
        assertThat(vm.viewport().ty()).isEqualTo(20);
    }
}
