package org.robograph.ide.editor.document;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.Function;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Trigger;

class UndoStackTest {

    /** p1 -> t1 -> p2, positioned. */
    static NetDocument typical() {
        NetDocument doc = new NetDocument("N");
        UndoStack s = new UndoStack(doc);
        s.execute(Edits.add("setup", List.of(PlaceNode.at("p1", 0, 0).withMarked(true),
                        TransitionNode.at("t1", 0, 50), PlaceNode.at("p2", 0, 100)),
                List.of(ArcEdge.of("p1", "t1", ArcKind.NORMAL), ArcEdge.of("t1", "p2", ArcKind.NORMAL))));
        return doc;
    }

    static Stream<Arguments> everyCommandKind() {
        List<Function<NetDocument, EditCommand>> cmds = List.of(
                d -> Edits.addNode(PlaceNode.at("p3", 10, 10)),
                d -> Edits.addArc(ArcEdge.of("p2", "t1", ArcKind.INHIBITOR)),
                d -> Edits.add("paste", List.of(PlaceNode.at("q1", 5, 5), TransitionNode.at("q2", 5, 55)),
                        List.of(ArcEdge.of("q1", "q2", ArcKind.READ))),
                d -> Edits.delete(d, List.of(ElementKey.transition("t1"))),
                d -> Edits.delete(d, List.of(ElementKey.arc("p1", "t1"), ElementKey.place("p2"))),
                d -> Edits.move(d, Map.of("p1", new Position(0, 0), "t1", new Position(0, 50)), 20, 30),
                d -> Edits.replace("rename", d.nodeOrNull("p1"), ((PlaceNode) d.nodeOrNull("p1")).withName("Start")),
                d -> Edits.replace("final", d.nodeOrNull("p2"), ((PlaceNode) d.nodeOrNull("p2")).withFinal(true)),
                d -> Edits.replace("trigger", d.nodeOrNull("t1"), ((TransitionNode) d.nodeOrNull("t1"))
                        .withTrigger(Optional.of(Trigger.OnMessage.of("go"))).withGuard(Optional.of(Expr.of("msg.ok")))
                        .withPriority(3)),
                d -> Edits.replace("action", d.nodeOrNull("p1"), ((PlaceNode) d.nodeOrNull("p1"))
                        .withActions(List.of(Action.Publish.of("say")))),
                d -> Edits.replace("bend", d.arc("p1", "t1").orElseThrow(),
                        d.arc("p1", "t1").orElseThrow().withPoints(List.of(new Position(30, 25)))),
                d -> Edits.replace("kind", d.arc("p1", "t1").orElseThrow(),
                        d.arc("p1", "t1").orElseThrow().withKind(ArcKind.READ)),
                d -> Edits.changeId("t1", "go"),
                d -> Edits.header("describe", d.header(), d.header().withName("M").withDescription(Optional.of("x"))));
        return cmds.stream().map(Arguments::of);
    }

    @ParameterizedTest
    @MethodSource("everyCommandKind")
    void everyCommandUndoesAndRedoesExactly(Function<NetDocument, EditCommand> make) {
        NetDocument doc = typical();
        UndoStack stack = new UndoStack(doc);
        PetriNet before = doc.toNet();
        stack.execute(make.apply(doc));
        PetriNet after = doc.toNet();
        assertThat(after).isNotEqualTo(before);

        stack.undo();
        assertThat(doc.toNet()).isEqualTo(before);
        stack.redo();
        assertThat(doc.toNet()).isEqualTo(after);
    }

    @Test
    void deleteRestoresDeclarationOrder() {
        NetDocument doc = typical();
        UndoStack stack = new UndoStack(doc);
        stack.execute(Edits.delete(doc, List.of(ElementKey.place("p1"))));
        assertThat(doc.arcs()).hasSize(1);
        stack.undo();
        assertThat(doc.places()).extracting(PlaceNode::id).containsExactly("p1", "p2");
        assertThat(doc.arcs()).extracting(ArcEdge::from).containsExactly("p1", "t1");
    }

    @Test
    void changeIdRewritesArcs() {
        NetDocument doc = typical();
        new UndoStack(doc).execute(Edits.changeId("t1", "go"));
        assertThat(doc.arcs()).extracting(ArcEdge::label).containsExactly("p1->go", "go->p2");
    }

    @Test
    void dirtyFollowsTheSavePoint() {
        NetDocument doc = typical();
        UndoStack stack = new UndoStack(doc);
        assertThat(stack.isDirty()).isFalse();
        stack.execute(Edits.addNode(PlaceNode.at("p9", 0, 0)));
        assertThat(stack.isDirty()).isTrue();
        stack.markSaved();
        stack.undo();
        assertThat(stack.isDirty()).isTrue();
        stack.redo();
        assertThat(stack.isDirty()).isFalse();
        stack.undo();
        stack.execute(Edits.addNode(PlaceNode.at("p8", 0, 0)));
        stack.undo();
        assertThat(stack.isDirty()).as("save point lost by a new branch").isTrue();
    }

    @Test
    void newEditClearsRedo() {
        NetDocument doc = typical();
        UndoStack stack = new UndoStack(doc);
        stack.execute(Edits.addNode(PlaceNode.at("p9", 0, 0)));
        stack.undo();
        assertThat(stack.canRedo()).isTrue();
        stack.execute(Edits.addNode(PlaceNode.at("p8", 0, 0)));
        assertThat(stack.canRedo()).isFalse();
        assertThat(stack.undoDescription()).contains("add place 'p8'");
    }

    @Test
    void moveCarriesBendPointsOfArcsBetweenMovedNodes() {
        NetDocument doc = typical();
        UndoStack stack = new UndoStack(doc);
        stack.execute(Edits.replace("bend", doc.arc("p1", "t1").orElseThrow(),
                doc.arc("p1", "t1").orElseThrow().withPoints(List.of(new Position(30, 25)))));
        stack.execute(Edits.move(doc, Map.of("p1", new Position(0, 0), "t1", new Position(0, 50)), 10, 10));
        assertThat(doc.arc("p1", "t1").orElseThrow().points()).containsExactly(new Position(40, 35));
    }
}
