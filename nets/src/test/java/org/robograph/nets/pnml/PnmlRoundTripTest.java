package org.robograph.nets.pnml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.robograph.nets.analysis.PnmlSamples;
import org.robograph.nets.analysis.PtNet;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

class PnmlRoundTripTest {

    static PetriNet goPoint() {
        return PetriNet.builder("GO_POINT")
                .description("Drive to (x, y) & report <result>.")
                .parameter(Parameter.required("x", ValueType.NUMBER))
                .parameter(Parameter.withDefault("timeout", ValueType.NUMBER, "120"))
                .variable(Variable.of("return", ValueType.STRING, "'none'"))
                .place(new Place("set_goal", "Set Goal", true, false, Optional.of(new Position(80, 60)),
                        List.of(Action.Publish.of("set_goal", NamedExpr.of("x", "params.x")))))
                .place(new Place("go", "Go", false, false, Optional.of(new Position(80.5, 160)), List.of(
                        new Action.RunNet("SHOW_POINT", Optional.of(Expr.of("'s1'")), Optional.empty(),
                                Optional.of(RunMode.PARALLEL), Optional.empty(), List.of(NamedExpr.of("x", "params.x"))),
                        new Action.LogMessage(Expr.of("'going'")))))
                .place(new Place("end", "END", false, true, Optional.empty(), List.of()))
                .transition(new Transition("path", "Path", Optional.of(new Position(80, 110)), 2,
                        Optional.of(Trigger.OnMessage.of("navigator_plan")), Optional.of(Expr.of("msg.ok && 1 < 2")),
                        List.of(new Action.StartTimer("go", Expr.of("params.timeout")))))
                .transition(new Transition("time_out", "Time out", Optional.empty(), 0,
                        Optional.of(new Trigger.OnTimer("go")), Optional.empty(),
                        List.of(new Action.SetVariable("return", Expr.of("'timeout'")), new Action.StopTimer("go"),
                                new Action.CancelNet(Expr.of("'s1'")))))
                .arc(new Arc(Optional.of("a1"), "set_goal", "path", ArcKind.NORMAL, List.of()))
                .arc(new Arc(Optional.of("a2"), "path", "go", ArcKind.NORMAL, List.of(new Position(90, 130))))
                .arc(new Arc(Optional.of("a3"), "go", "time_out", ArcKind.NORMAL, List.of()))
                .arc(new Arc(Optional.of("a4"), "end", "path", ArcKind.INHIBITOR, List.of()))
                .arc(new Arc(Optional.of("a5"), "set_goal", "time_out", ArcKind.READ, List.of()))
                .arc(new Arc(Optional.of("a6"), "time_out", "end", ArcKind.NORMAL, List.of()))
                .build();
    }

    static PnmlDocument parse(String xml) {
        return PnmlReader.read(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)), "test.pnml");
    }

    @Test
    void taskNetSurvivesARoundTripWithActionsGuardsTriggersAndPositions() {
        PetriNet net = goPoint();
        PetriNet back = parse(PnmlWriter.write(net)).toPetriNet();
        assertThat(back).isEqualTo(net);
    }

    @Test
    void exportIsAPtNetOtherToolsCanRead() {
        String xml = PnmlWriter.write(goPoint());
        assertThat(xml).contains("<pnml xmlns=\"http://www.pnml.org/version-2009/grammar/pnml\">",
                "type=\"http://www.pnml.org/version-2009/grammar/ptnet\"",
                "<initialMarking>", "<toolspecific tool=\"RoboGraph\" version=\"1\">",
                "<position x=\"80\" y=\"60\"/>");
    }

    static Stream<Path> samples() throws java.io.IOException {
        return Files.list(PnmlSamples.folder()).filter(Files::isDirectory).map(d -> d.resolve("model.pnml")).sorted();
    }

    @Test
    void contestModelsSurviveARoundTrip() throws java.io.IOException {
        List<Path> files = samples().toList();
        assertThat(files).hasSize(4);
        for (Path f : files) {
            PtNet net = PnmlReader.read(f).net();
            PtNet back = parse(PnmlWriter.write(net)).net();
            assertThat(back).isEqualTo(net);
        }
    }

    @Test
    void weightedNetHasNoBinaryReading() {
        String xml = """
                <pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">
                  <net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
                    <place id="p"><initialMarking><text>3</text></initialMarking></place>
                    <transition id="t"/>
                    <arc id="a" source="p" target="t"><inscription><text>2</text></inscription></arc>
                  </page></net>
                </pnml>""";
        PnmlDocument doc = parse(xml);
        assertThat(doc.net().places().get(0).initial()).isEqualTo(3);
        assertThat(doc.net().arcs().get(0).weight()).isEqualTo(2);
        assertThatThrownBy(doc::toPetriNet).isInstanceOf(PnmlException.class)
                .hasMessageContaining("place 'p' has initial marking 3")
                .hasMessageContaining("arc 'a' has weight 2")
                .hasMessageContaining("--semantics pt");
    }

    @Test
    void doctypesAndEntitiesAreRefused() {
        String xxe = """
                <?xml version="1.0"?>
                <!DOCTYPE pnml [<!ENTITY x SYSTEM "file:///etc/passwd">]>
                <pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml"><net id="&x;" type="ptnet"/></pnml>""";
        assertThatThrownBy(() -> parse(xxe)).isInstanceOf(PnmlException.class).hasMessageNotContaining("root:");
    }

    @Test
    void otherNetTypesAreRefusedWithTheReason() {
        String xml = """
                <pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">
                  <net id="n" type="http://www.pnml.org/version-2009/grammar/symmetricnet"/></pnml>""";
        assertThatThrownBy(() -> parse(xml)).isInstanceOf(PnmlException.class).hasMessageContaining("only P/T nets");
    }

    @Test
    void danglingArcsAreReportedWithTheirIds() {
        String xml = """
                <pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">
                  <net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
                    <place id="p"/><arc id="a" source="p" target="nowhere"/>
                  </page></net></pnml>""";
        assertThatThrownBy(() -> parse(xml)).isInstanceOf(PnmlException.class)
                .hasMessageContaining("arc 'a' refers to unknown node 'nowhere'");
    }

    @Test
    void otherToolsBendPointsAndPositionsAreRead() {
        String xml = """
                <pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">
                  <net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
                    <place id="p"><graphics><position x="10" y="20.5"/></graphics></place>
                    <transition id="t"><name><text>Tee</text></name></transition>
                    <arc id="a" source="p" target="t"><graphics><position x="5" y="6"/></graphics></arc>
                  </page></net></pnml>""";
        PetriNet net = parse(xml).toPetriNet();
        assertThat(net.places().get(0).position()).contains(new Position(10, 20.5));
        assertThat(net.transitions().get(0).name()).isEqualTo("Tee");
        assertThat(net.arcs().get(0).points()).containsExactly(new Position(5, 6));
    }

    @Test
    void negativeInitialMarkingsAreReported() {
        String xml = """
                <pnml xmlns="http://www.pnml.org/version-2009/grammar/pnml">
                  <net id="n" type="http://www.pnml.org/version-2009/grammar/ptnet"><page id="g">
                    <place id="p"><initialMarking><text>-2</text></initialMarking></place>
                  </page></net></pnml>""";
        assertThatThrownBy(() -> parse(xml)).isInstanceOf(PnmlException.class)
                .hasMessageContaining("negative initial marking -2");
    }
}
