package org.robograph.nets.xml;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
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

class NetWriterTest {
    static Stream<Path> libraryFiles() throws IOException {
        return Files.list(Path.of("library")).filter(p -> p.toString().endsWith(".net.xml")).sorted().toList().stream();
    }

    @ParameterizedTest
    @MethodSource("libraryFiles")
    void libraryNetRoundTripsExactly(Path file) {
        PetriNet net = NetReader.read(file);

        String written = NetWriter.write(net);

        assertThat(NetReader.read(written, file.toString())).isEqualTo(net);
        assertThat(NetWriter.write(NetReader.read(written, file.toString()))).isEqualTo(written);
    }

    @ParameterizedTest
    @MethodSource("libraryFiles")
    void libraryFileIsInCanonicalForm(Path file) throws IOException {
        assertThat(NetWriter.write(NetReader.read(file))).isEqualTo(Files.readString(file));
    }

    @Test
    void netUsingEveryElementRoundTrips() {
        PetriNet net = everything();

        assertThat(NetReader.read(NetWriter.write(net), "all.net.xml")).isEqualTo(net);
    }

    @Test
    void writesTheCanonicalForm() {
        PetriNet net = PetriNet.builder("SMALL")
                .description("A <small> & \"quoted\" net.")
                .parameter(Parameter.withDefault("n", ValueType.INTEGER, "3"))
                .markedPlace("a", new Action.LogMessage(Expr.of("'a' + params.n")))
                .place(new Place("b", "B\nsecond line", false, true, Optional.of(new Position(10.5, -2)), List.of()))
                .transition(new Transition("t", "T", Optional.empty(), 2, Optional.of(Trigger.OnMessage.of("go")),
                        Optional.of(Expr.of("msg.n < params.n && true")), List.of()))
                .arc(new Arc(Optional.empty(), "a", "t", ArcKind.NORMAL, List.of(new Position(1, 2))))
                .arc("t", "b")
                .build();

        assertThat(NetWriter.write(net)).isEqualTo("""
                <?xml version="1.0" encoding="UTF-8"?>
                <net xmlns="urn:robograph:net:1" name="SMALL">
                  <description>A &lt;small> &amp; "quoted" net.</description>
                  <parameters>
                    <param name="n" type="integer" default="3"/>
                  </parameters>
                  <places>
                    <place id="a" name="a" marked="true">
                      <log>'a' + params.n</log>
                    </place>
                    <place id="b" name="B&#10;second line" final="true" x="10.5" y="-2"/>
                  </places>
                  <transitions>
                    <transition id="t" name="T" priority="2">
                      <on type="go"/>
                      <guard>msg.n &lt; params.n &amp;&amp; true</guard>
                    </transition>
                  </transitions>
                  <arcs>
                    <arc from="a" to="t">
                      <point x="1" y="2"/>
                    </arc>
                    <arc from="t" to="b"/>
                  </arcs>
                </net>
                """);
    }

    @Test
    void writesToAFile(@TempDir Path dir) {
        Path file = dir.resolve("all.net.xml");

        NetWriter.write(everything(), file);

        assertThat(NetReader.read(file)).isEqualTo(everything());
    }

    static PetriNet everything() {
        return PetriNet.builder("ALL")
                .description("every element kind")
                .parameter(Parameter.required("x", ValueType.NUMBER))
                .parameter(Parameter.withDefault("who", ValueType.STRING, "'r1/*'"))
                .parameter(Parameter.withDefault("points", ValueType.LIST, "[{'x': 1, 'y': 2}]"))
                .parameter(Parameter.withDefault("options", ValueType.MAP, "{'fast': true}"))
                .parameter(Parameter.withDefault("flag", ValueType.BOOLEAN, "false"))
                .parameter(Parameter.required("anything", ValueType.ANY))
                .variable(Variable.of("return", ValueType.STRING, "'none'"))
                .variable(new Variable("count", ValueType.INTEGER, Optional.empty()))
                .place(new Place("start", "Start", true, false, Optional.of(new Position(0.25, 1e-3)), List.of(
                        new Action.Publish("set_goal", Optional.of(Expr.of("'r1/navigator'")),
                                List.of(NamedExpr.of("x", "params.x"), NamedExpr.of("y", "2 * 3")), Optional.empty()),
                        new Action.Publish("say_text", Optional.empty(), List.of(), Optional.of(Expr.of("{'text': 'hi'}"))),
                        new Action.StartTimer("watchdog", Expr.of("30")),
                        new Action.RunNet("GO_POINT", Optional.of(Expr.of("'PN1'")), Optional.of(Expr.of("'r2/dispatch'")),
                                Optional.of(RunMode.SERIAL), Optional.of(Expr.of("5")),
                                List.of(NamedExpr.of("x", "params.x"), NamedExpr.of("y", "1"))),
                        new Action.RunNet("PATROL", Optional.empty(), Optional.empty(), Optional.empty(), Optional.empty(),
                                List.of()))))
                .place(new Place("end", "End", false, true, Optional.empty(), List.of(
                        new Action.StopTimer("watchdog"), new Action.CancelNet(Expr.of("'PN1'")),
                        new Action.LogMessage(Expr.of("'done: ' + vars.return")))))
                .place("side")
                .transition(new Transition("go", "Go", Optional.of(new Position(5, 6)), -3,
                        Optional.of(new Trigger.OnMessage("End_Petri_Net", Optional.of(params()))),
                        Optional.of(Expr.of("msg.id == 'PN1'")),
                        List.of(new Action.SetVariable("return", Expr.of("msg.result")))))
                .transition(new Transition("late", "Late", Optional.empty(), 0, Optional.of(new Trigger.OnTimer("watchdog")),
                        Optional.empty(), List.of(new Action.SetVariable("count", Expr.of("1")))))
                .transition("now")
                .arc(new Arc(Optional.of("a1"), "start", "go", ArcKind.NORMAL, List.of(new Position(1, 1), new Position(2, 3))))
                .arc("go", "end")
                .arc("start", "late")
                .arc("late", "end")
                .arc("side", "now", ArcKind.READ)
                .arc("end", "now", ArcKind.INHIBITOR)
                .arc("now", "side")
                .build();
    }

    private static String params() {
        return "r1/*";
    }
}
