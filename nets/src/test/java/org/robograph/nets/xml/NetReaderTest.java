package org.robograph.nets.xml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;

import org.junit.jupiter.api.Test;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;

class NetReaderTest {
    static final Path GO_POINT = Path.of("library/go_point.net.xml");

    @Test
    void readsTheFormatExampleIntoTheModel() {
        PetriNet net = NetReader.read(GO_POINT);

        assertThat(net.name()).isEqualTo("GO_POINT");
        assertThat(net.parameters()).contains(Parameter.withDefault("timeout", ValueType.NUMBER, "120"));
        assertThat(net.place("set_goal")).contains(new Place("set_goal", "Set Goal", true, false,
                Optional.of(new Position(80, 60)),
                List.of(Action.Publish.of("set_goal", NamedExpr.of("x", "params.x"), NamedExpr.of("y", "params.y")))));
        assertThat(net.transition("path")).contains(new Transition("path", "Path", Optional.of(new Position(80, 110)),
                0, Optional.of(Trigger.OnMessage.of("navigator_plan")), Optional.of(Expr.of("msg.ok")),
                List.of(new Action.StartTimer("go", Expr.of("params.timeout")))));
        assertThat(net.transition("time_out").flatMap(Transition::trigger)).contains(new Trigger.OnTimer("go"));
        assertThat(net.transition("no_path").flatMap(Transition::guard)).contains(Expr.of("!msg.ok"));
        assertThat(net.arcs()).hasSize(10).contains(Arc.of("go", "time_out"), Arc.of("no_path", "end"));
    }

    @Test
    void pathStringAndStreamReadTheSameNet() throws Exception {
        String xml = Files.readString(GO_POINT);

        PetriNet fromPath = NetReader.read(GO_POINT);

        assertThat(NetReader.read(xml, "go_point.net.xml")).isEqualTo(fromPath);
        assertThat(NetReader.read(new ByteArrayInputStream(xml.getBytes(StandardCharsets.UTF_8)), "go")).isEqualTo(fromPath);
    }

    @Test
    void absentNameDefaultsToTheIdAndExpressionTextIsStripped() {
        PetriNet net = NetReader.read("""
                <net xmlns="urn:robograph:net:1" name="N">
                  <places><place id="p" marked="true"/></places>
                  <transitions>
                    <transition id="t">
                      <guard>
                        now &gt; 3
                      </guard>
                    </transition>
                  </transitions>
                  <arcs><arc from="p" to="t" kind="read"/></arcs>
                </net>
                """, "n.net.xml");

        assertThat(net.place("p").map(Place::name)).contains("p");
        assertThat(net.transition("t").flatMap(Transition::guard)).contains(Expr.of("now > 3"));
        assertThat(net.arcs()).containsExactly(Arc.of("p", "t", ArcKind.READ));
    }

    @Test
    void reportsEveryProblemOfAFileInLineOrder() {
        NetFormatException e = catchThrowableOfType(NetFormatException.class, () -> NetReader.read("""
                <net xmlns="urn:robograph:net:1" name="N">
                  <places>
                    <place id="p" colour="red"/>
                    <place id="p"/>
                  </places>
                  <transitions>
                    <transition id="t" priority="1.5">
                      <guard>vars.nope</guard>
                    </transition>
                  </transitions>
                  <arcs>
                    <arc from="p" to="q"/>
                  </arcs>
                </net>
                """, "n.net.xml"));

        assertThat(e.problems()).extracting(SourceProblem::toString).containsExactly(
                "n.net.xml:3:5: place 'p': unknown attribute 'colour' (allowed: final, id, marked, name, x, y)",
                "n.net.xml:4:5: place 'p': duplicate id 'p'",
                "n.net.xml:7:5: transition 't': priority '1.5' is not an integer",
                "n.net.xml:7:5: transition 't': guard: undeclared variable 'nope' (column 1)",
                "n.net.xml:12:5: arc 'p->q' refers to unknown transition 'q'");
    }

    @Test
    void schemaProblemsTheStructuralChecksDoNotCoverAreReportedAtTheElement() {
        NetFormatException e = catchThrowableOfType(NetFormatException.class, () -> NetReader.read("""
                <net xmlns="urn:robograph:net:1" name="N">
                  <places><place id="p" marked="true"/></places>
                  <description>after the places</description>
                </net>
                """, "n.net.xml"));

        assertThat(e.problems()).hasSize(1);
        SourceProblem p = e.problems().get(0);
        assertThat(p.line()).isEqualTo(3);
        assertThat(p.column()).isEqualTo(3);
        assertThat(p.message()).startsWith("description: schema: Invalid content was found starting with element '{description}'");
    }

    @Test
    void aNetInNoNamespaceIsRefused() {
        NetFormatException e = catchThrowableOfType(NetFormatException.class,
                () -> NetReader.read("<net name=\"N\"><places><place id=\"p\"/></places></net>", "n.net.xml"));

        assertThat(e.problems()).extracting(SourceProblem::message).containsExactly(
                "net: wrong namespace: expected xmlns=\"urn:robograph:net:1\" (format version 1), found no namespace");
    }

    @Test
    void declaredEncodingIsHonouredForBytesAndIgnoredForText() {
        String xml = "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<net xmlns=\"urn:robograph:net:1\" name=\"N\">"
                + "<places><place id=\"p\" name=\"Caf\u00e9\"/></places></net>";

        PetriNet fromText = NetReader.read(xml, "n.net.xml");
        PetriNet fromBytes = NetReader.read(new ByteArrayInputStream(xml.getBytes(StandardCharsets.ISO_8859_1)), "n");

        assertThat(fromText.place("p").map(Place::name)).contains("Caf\u00e9");
        assertThat(fromBytes).isEqualTo(fromText);
    }
}
