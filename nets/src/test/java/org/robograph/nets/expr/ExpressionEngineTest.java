package org.robograph.nets.expr;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class ExpressionEngineTest {
    private final ExpressionEngine engine = ExpressionEngine.shared();

    private Object eval(String source, EvaluationContext context) {
        return engine.compile(source).evaluate(context);
    }

    private Object eval(String source) {
        return eval(source, new SimpleEvaluationContext());
    }

    @Test
    void evaluatesArithmeticComparisonsAndStrings() {
        assertThat(eval("1 + 2 * 3")).isEqualTo(7);
        assertThat(eval("7 % 4")).isEqualTo(3);
        assertThat(eval("2 < 3 && !(1 == 2)")).isEqualTo(true);
        assertThat(eval("'a' + 'b'")).isEqualTo("ab");
        assertThat(eval("true ? 'y' : 'n'")).isEqualTo("y");
    }

    @Test
    void integerDivisionThatDoesNotDivideEvenlyGivesTheRealQuotient() {
        assertThat(eval("5 / 2")).isEqualTo(2.5);
        assertThat(eval("6 / 2")).isEqualTo(3);
    }

    @Test
    void readsParamsVarsGlobalsMessageAndSender() {
        var ctx = new SimpleEvaluationContext().param("x", 1.5).var("n", 2).global("robot", "r1")
                .msg(Map.of("ok", true, "pose", Map.of("x", 3)), "r1/navigator").now(12.5);
        assertThat(eval("params.x + vars.n", ctx)).isEqualTo(3.5);
        assertThat(eval("globals.robot", ctx)).isEqualTo("r1");
        assertThat(eval("msg.ok && msg.pose.x == 3", ctx)).isEqualTo(true);
        assertThat(eval("sender", ctx)).isEqualTo("r1/navigator");
        assertThat(eval("now", ctx)).isEqualTo(12.5);
    }

    @Test
    void buildsListAndMapLiteralsAsPlainValues() {
        assertThat(eval("[1, 2, 3]")).isEqualTo(List.of(1, 2, 3));
        assertThat(eval("{'x': 1, 'y': 'a'}")).isEqualTo(Map.of("x", 1, "y", "a"));
    }

    @Test
    void lastReturnsTheRememberedPayloadOrNull() {
        var ctx = new SimpleEvaluationContext().seen("robot_pose", Map.of("x", 4.0));
        assertThat(eval("last('robot_pose').x", ctx)).isEqualTo(4.0);
        assertThat(eval("last('battery') == null", ctx)).isEqualTo(true);
    }

    @Test
    void mathFunctionsAreAvailableUnqualified() {
        assertThat(eval("distance(0, 0, 3, 4)")).isEqualTo(5.0);
        assertThat(eval("max(2, 7)")).isEqualTo(7.0);
        assertThat(eval("has({'a': 1}, 'a')")).isEqualTo(true);
    }

    @Test
    void timerFunctionsReadTheContext() {
        assertThat(eval("timer.running('go')")).isEqualTo(false);
        assertThat(eval("timer.elapsed('go')")).isEqualTo(0.0);
    }

    @Test
    void readingAMissingFieldIsAnErrorNamingTheField() {
        var ctx = new SimpleEvaluationContext().msg(Map.of("ok", true), "r1/x");
        assertThatThrownBy(() -> eval("msg.reached", ctx))
                .isInstanceOf(EvaluationException.class)
                .hasMessageContaining("no field 'reached'");
    }

    @Test
    void readingFromAnAbsentMessageIsAnError() {
        assertThatThrownBy(() -> eval("msg.ok")).isInstanceOf(EvaluationException.class);
    }

    @Test
    void arithmeticWithNullIsAnErrorButComparingWithNullIsNot() {
        var ctx = new SimpleEvaluationContext().var("v", null);
        assertThatThrownBy(() -> eval("vars.v + 1", ctx)).isInstanceOf(EvaluationException.class);
        assertThat(eval("vars.v == null", ctx)).isEqualTo(true);
    }

    @Test
    void guardMustBeBoolean() {
        assertThatThrownBy(() -> engine.compile("1 + 1").test(new SimpleEvaluationContext()))
                .isInstanceOf(EvaluationException.class).hasMessageContaining("not a boolean");
    }

    @ParameterizedTest
    @ValueSource(strings = {
        "''.getClass()",
        "''.class",
        "''.getClass().forName('java.lang.Runtime')",
        "msg.getClass()",
        "java.lang.Runtime.getRuntime()",
        "vars.put('x', 1)",
        "params.clear()",
        "'abc'.getBytes()",
        "[].getClass().getClassLoader()",
        "host:exec('ls')"
    })
    void sandboxRefusesClassAccessReflectionAndSideEffectsAtRunTime(String source) {
        var ctx = new SimpleEvaluationContext().var("x", 1).param("p", 1).msg(Map.of("a", 1), "r1/x");
        assertThatThrownBy(() -> eval(source, ctx)).isInstanceOf(ExpressionException.class);
    }

    @ParameterizedTest
    @ValueSource(strings = {
        "new('java.lang.Runtime')",
        "new('java.io.File', '/etc/passwd')",
        "x = 1",
        "vars.x = 1",
        "while (true) {}",
        "for (i : [1,2]) { i }",
        "function(a) { a }",
        "(a) -> a",
        "#pragma jexl.namespace.rt java.lang.Runtime\n 1",
        "var a = 1; a",
        "vars.n++"
    })
    void sandboxRefusesNewLoopsAssignmentsLambdasAndPragmasAtCompileTime(String source) {
        assertThatThrownBy(() -> engine.compile(source)).isInstanceOf(ExpressionSyntaxException.class);
    }

    @Test
    void syntaxErrorsCarryTheColumn() {
        var problems = engine.check("msg.ok && (", DeclaredNames.none());
        assertThat(problems).hasSize(1);
        assertThat(problems.get(0).column()).isGreaterThan(1);
        assertThat(problems.get(0).message()).startsWith("syntax error");
    }

    @Test
    void checkReportsUndeclaredVariablesAndParametersWithTheirColumn() {
        var declared = new DeclaredNames(Set.of("x"), Set.of("return"));
        var problems = engine.check("params.x + params.y > vars.count", declared);
        assertThat(problems).extracting(ExpressionProblem::message)
                .containsExactly("undeclared parameter 'y'", "undeclared variable 'count'");
        assertThat(problems).extracting(ExpressionProblem::column).containsExactly(12, 23);
    }

    @Test
    void checkIgnoresNamesInsideStringLiterals() {
        assertThat(engine.check("'vars.nothing' + params['x']", new DeclaredNames(Set.of("x"), Set.of()))).isEmpty();
    }

    @Test
    void checkFindsUndeclaredNamesInBracketAccess() {
        assertThat(engine.check("vars['missing']", DeclaredNames.none()))
                .extracting(ExpressionProblem::message).containsExactly("undeclared variable 'missing'");
    }

    @Test
    void checkReportsNamesOutOfScope() {
        var problems = engine.check("java.lang.Runtime", DeclaredNames.none());
        assertThat(problems).singleElement().satisfies(p -> assertThat(p.message()).contains("unknown name 'java'"));
    }

    @Test
    void checkAcceptsAllScopeNames() {
        var declared = new DeclaredNames(Set.of("x"), Set.of("v"));
        assertThat(engine.check("params.x + vars.v > now && msg.a == sender && globals.robot != null"
                + " && last('t') == null && timer.running('go')", declared)).isEmpty();
    }

    @Test
    void compilesEachSourceOnce() {
        assertThat(engine.compile("1 + 41")).isSameAs(engine.compile("1 + 41"));
    }
}
