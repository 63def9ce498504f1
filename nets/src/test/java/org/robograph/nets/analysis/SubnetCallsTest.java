package org.robograph.nets.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Optional;
import java.util.function.Function;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

/** Sub-net calls checked against the called nets' parameters and the results they can return. */
class SubnetCallsTest {
    private static final NetLibrary BUILT_IN = NetLibrary.builtIn();

    /** GO_POINT-like: returns 'none' (initial), 'reached' or 'timeout'. */
    private static final PetriNet GO = PetriNet.builder("GO")
            .parameter(Parameter.required("x", ValueType.NUMBER))
            .parameter(Parameter.withDefault("timeout", ValueType.INTEGER, "120"))
            .variable(Variable.of("return", ValueType.STRING, "'none'"))
            .markedPlace("go").finalPlace("end")
            .transition("ok", new Action.SetVariable("return", Expr.of("'reached'"))).chain("go", "ok", "end")
            .transition("late", new Action.SetVariable("return", Expr.of("'timeout'"))).chain("go", "late", "end")
            .build();

    /** Returns nothing: no 'return' variable. */
    private static final PetriNet SILENT = PetriNet.builder("SILENT").markedPlace("a").finalPlace("end")
            .transition("t").chain("a", "t", "end").build();

    /** Computes its result. */
    private static final PetriNet COMPUTED = PetriNet.builder("COMPUTED")
            .variable(Variable.of("return", ValueType.STRING, "'none'"))
            .markedPlace("a").finalPlace("end")
            .transition("t", new Action.SetVariable("return", Expr.of("'lap ' + 1"))).chain("a", "t", "end")
            .build();

    private static final Function<String, Optional<PetriNet>> LIBRARY = name -> switch (name) {
        case "GO" -> Optional.of(GO);
        case "SILENT" -> Optional.of(SILENT);
        case "COMPUTED" -> Optional.of(COMPUTED);
        default -> Optional.empty();
    };

    private static Action run(String net, String id, NamedExpr... args) {
        return new Action.RunNet(net, Optional.ofNullable(id).map(Expr::of), Optional.empty(), Optional.empty(),
                Optional.empty(), List.of(args));
    }

    /** A caller that runs {@code call} on entry and then waits for End_Petri_Net with {@code guard}. */
    private static PetriNet caller(Action call, String guard) {
        return PetriNet.builder("CALLER").markedPlace("calling", call).finalPlace("end")
                .transition("done", Trigger.OnMessage.of("End_Petri_Net"), guard).chain("calling", "done", "end")
                .build();
    }

    private static List<String> problems(PetriNet net) {
        return SubnetCalls.problems(net, LIBRARY);
    }

    @Test
    void comparingTheResultWithAValueTheCalledNetNeverReturnsIsReported() {
        PetriNet net = caller(run("GO", "'G1'", NamedExpr.of("x", "1")), "msg.id == 'G1' && msg.result == 'arrived'");
        assertThat(problems(net)).singleElement().asString()
                .contains("transition 'done'", "'arrived'", "net 'GO'", "'none'", "'reached'", "'timeout'");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '"', value = {
            "msg.id == 'G1' && msg.result == 'reached'",
            "'timeout' != msg.result",
            "msg.result == 'none' || msg.status != 'ok'",
            "msg.result == null",
            "msg.id == 'OTHER' && msg.result == 'reached'"})
    void comparingTheResultWithAValueTheCalledNetCanReturnIsAccepted(String guard) {
        assertThat(problems(caller(run("GO", "'G1'", NamedExpr.of("x", "1")), guard))).isEmpty();
    }

    @Test
    void theCallIsIdentifiedByTheNetNameToo() {
        PetriNet net = PetriNet.builder("CALLER")
                .markedPlace("a", run("GO", null, NamedExpr.of("x", "1")), run("SILENT", null))
                .finalPlace("end")
                .transition("done", Trigger.OnMessage.of("End_Petri_Net"), "msg.net == 'SILENT' && msg.result == 'reached'")
                .chain("a", "done", "end").build();
        assertThat(problems(net)).singleElement().asString()
                .contains("net 'SILENT'", "no 'return' variable");
    }

    @Test
    void withoutIdentificationTheResultMayComeFromAnyCalledNet() {
        PetriNet net = PetriNet.builder("CALLER")
                .markedPlace("a", run("GO", null, NamedExpr.of("x", "1")), run("SILENT", null))
                .finalPlace("end")
                .transition("done", Trigger.OnMessage.of("End_Petri_Net"), "msg.result == 'reached' || msg.result == 'x'")
                .chain("a", "done", "end").build();
        assertThat(problems(net)).singleElement().asString().contains("'x'", "none of nets [GO, SILENT]");
    }

    @Test
    void aCalledNetThatComputesItsResultIsNotJudged() {
        assertThat(problems(caller(run("COMPUTED", "'C'"), "msg.id == 'C' && msg.result == 'lap 2'"))).isEmpty();
        assertThat(SubnetCalls.results(COMPUTED)).isEmpty();
    }

    @Test
    void theResultsOfANetAreItsInitialReturnAndItsLiteralAssignments() {
        assertThat(SubnetCalls.results(GO)).contains(java.util.Set.of("none", "reached", "timeout"));
        assertThat(SubnetCalls.results(SILENT)).contains(java.util.Set.of());
    }

    @Test
    void resultsUsedInActionsAreCheckedAsWellAsGuards() {
        PetriNet net = PetriNet.builder("CALLER").markedPlace("calling", run("GO", "'G1'", NamedExpr.of("x", "1")))
                .finalPlace("end")
                .transition("done", Trigger.OnMessage.of("End_Petri_Net"), "msg.id == 'G1'",
                        new Action.LogMessage(Expr.of("msg.result == 'done' ? 'yes' : 'no'")))
                .chain("calling", "done", "end").build();
        assertThat(problems(net)).singleElement().asString().contains("'done'");
    }

    @Test
    void anArgumentTheCalledNetDoesNotDeclareIsReported() {
        PetriNet net = caller(run("GO", "'G1'", NamedExpr.of("x", "1"), NamedExpr.of("speed", "2")), "msg.id == 'G1'");
        assertThat(problems(net)).singleElement().asString().contains("argument 'speed'", "parameters: [x, timeout]");
    }

    @Test
    void aMissingRequiredParameterIsReportedAndADefaultedOneIsNot() {
        PetriNet net = caller(run("GO", "'G1'"), "msg.id == 'G1'");
        assertThat(problems(net)).singleElement().asString().contains("required parameter 'x'");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', quoteCharacter = '"', value = {"x|'one'|expects number", "timeout|1.5|expects integer", "x|true|expects number"})
    void aLiteralArgumentOfTheWrongTypeIsReported(String param, String value, String expected) {
        NamedExpr[] args = param.equals("x") ? new NamedExpr[] {NamedExpr.of("x", value)}
                : new NamedExpr[] {NamedExpr.of("x", "1"), NamedExpr.of(param, value)};
        PetriNet net = caller(run("GO", "'G1'", args), "msg.id == 'G1'");
        assertThat(problems(net)).singleElement().asString().contains("argument '" + param + "'", expected);
    }

    @Test
    void wellTypedAndComputedArgumentsAreAccepted() {
        PetriNet net = caller(run("GO", "'G1'", NamedExpr.of("x", "params.x * 2"), NamedExpr.of("timeout", "30")),
                "msg.id == 'G1'");
        assertThat(problems(net)).isEmpty();
    }

    @Test
    void aNetMissingFromTheLibraryIsReported() {
        assertThat(problems(caller(run("NOPE", null), "true"))).singleElement().asString()
                .contains("'NOPE', which is not in the library");
    }

    @Test
    void theAnalyzerReportsResultProblemsAsProblems() {
        PetriNet net = caller(run("GO", "'G1'", NamedExpr.of("x", "1")), "msg.id == 'G1' && msg.result == 'arrived'");
        AnalysisReport r = Analyzer.analyzeBinary(net, Analyzer.Options.defaults().withLibrary(LIBRARY));
        assertThat(r.subnetProblems()).hasSize(1);
        assertThat(r.hasProblems()).isTrue();
        assertThat(Analyzer.analyzeBinary(net, Analyzer.Options.defaults()).subnetProblems()).isEmpty();
    }

    @Test
    void theLibraryNetsCallGoPointWithResultsItReturns() {
        for (String name : BUILT_IN.names()) {
            assertThat(SubnetCalls.problems(BUILT_IN.find(name).orElseThrow(), BUILT_IN::find)).as(name).isEmpty();
        }
        assertThat(SubnetCalls.results(BUILT_IN.find("GO_POINT").orElseThrow()).orElseThrow())
                .containsExactlyInAnyOrder("none", "reached", "not_reached", "timeout");
    }

    @Test
    void literalsAreParsedExactlyAndOnlyWhole() {
        assertThat(SubnetCalls.literal(" 'it\\'s' ")).contains("it's");
        assertThat(SubnetCalls.literal("-2.50")).contains(new java.math.BigDecimal("-2.50"));
        assertThat(SubnetCalls.literal("'a' + 'b'")).isEmpty();
        assertThat(SubnetCalls.literal("params.x")).isEmpty();
        assertThat(SubnetCalls.literal("true")).contains(Boolean.TRUE);
    }
}
