package org.robograph.ide.canvas;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.PetriNetBuilder;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Transition;

class AutoLayoutTest {

    /** The library net with every position removed, as a PNML import without graphics would be. */
    static PetriNet withoutPositions(PetriNet net) {
        List<Place> places = net.places().stream().map(p -> new Place(p.id(), p.name(), p.marked(), p.isFinal(),
                java.util.Optional.empty(), p.actions())).toList();
        List<Transition> ts = net.transitions().stream().map(t -> new Transition(t.id(), t.name(),
                java.util.Optional.empty(), t.priority(), t.trigger(), t.guard(), t.actions())).toList();
        return new PetriNet(net.name(), net.description(), net.parameters(), net.variables(), places, ts, net.arcs());
    }

    @Test
    void layoutGivesEveryNodeItsOwnSpace() {
        PetriNet net = withoutPositions(NetLibrary.builtIn().find("GO_POINT").orElseThrow());
        NetDocument doc = NetDocument.fromNet(net);
        assertThat(doc.hasUnpositionedNodes()).isTrue();

        Map<String, Position> pos = AutoLayout.layout(doc);

        assertThat(pos).hasSize(doc.size());
        List<NetNode> placed = new ArrayList<>();
        doc.places().forEach(p -> placed.add(p.at(pos.get(p.id()).x(), pos.get(p.id()).y())));
        doc.transitions().forEach(t -> placed.add(t.at(pos.get(t.id()).x(), pos.get(t.id()).y())));
        for (int i = 0; i < placed.size(); i++) {
            for (int j = i + 1; j < placed.size(); j++) {
                assertThat(Shapes.overlap(placed.get(i), placed.get(j), 4))
                        .as(placed.get(i).id() + " vs " + placed.get(j).id()).isFalse();
            }
        }
    }

    @Test
    void layersFollowBfsDepthFromTheMarkedPlace() {
        PetriNet net = withoutPositions(NetLibrary.builtIn().find("GO_POINT_SIMPLE").orElseThrow());
        Map<String, Position> pos = AutoLayout.layout(NetDocument.fromNet(net));
        assertThat(pos.get("set_goal").y()).isLessThan(pos.get("path").y());
        assertThat(pos.get("path").y()).isLessThan(pos.get("go").y());
        assertThat(pos.get("stop").y()).isLessThan(pos.get("end").y());
    }

    @Test
    void disconnectedAndCyclicNodesAreLaidOutToo() {
        PetriNetBuilder b = PetriNet.builder("C");
        b.place("a").transition("t").arc("a", "t").arc("t", "a").place("lonely");
        Map<String, Position> pos = AutoLayout.layout(NetDocument.fromNet(b.build()));
        assertThat(pos).containsKeys("a", "t", "lonely");
        assertThat(pos.values()).doesNotHaveDuplicates();
    }
}
