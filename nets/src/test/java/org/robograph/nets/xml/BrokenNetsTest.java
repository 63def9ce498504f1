package org.robograph.nets.xml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The folder of broken nets ({@code src/test/resources/broken}, one file per error kind): each file
 * fails with exactly one problem, at the line and column and with the message given here.
 */
class BrokenNetsTest {
    static final Path BROKEN = Path.of("src/test/resources/broken");

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', quoteCharacter = '"', textBlock = """
            arc-place-to-place                | 12 | 5  | arc 'p1->p2' joins two places ('p1' to 'p2'); an arc joins a place and a transition
            arc-to-unknown-place              | 12 | 5  | arc 'a3' refers to unknown place 'gox'
            arc-transition-to-transition      | 13 | 5  | arc 't1->t2' joins two transitions ('t1' to 't2'); an arc joins a place and a transition
            bad-arc-kind                      | 11 | 5  | arc 'p1->t1': kind 'test' is not normal, read or inhibitor
            bad-boolean                       | 4  | 5  | place 'p1': marked 'yes' is not true or false
            bad-parameter-type                | 4  | 5  | parameter 'speed': unknown type 'float' (number, integer, string, boolean, list, map, any)
            bad-priority                      | 8  | 5  | transition 't1': priority 'high' is not an integer
            bad-run-mode                      | 5  | 7  | place 'p1': run 'GO_POINT': mode 'fast' is not serial or parallel
            default-does-not-match-type       | 4  | 5  | parameter 'timeout': default 'soon' does not match type number
            doctype                           | 2  | 1  | DOCTYPE is not allowed: net files may not use DTDs or entity declarations
            duplicate-arc                     | 13 | 5  | arc 'p1->t1': duplicates an earlier arc from 'p1' to 't1'
            duplicate-id-place-and-transition | 8  | 5  | transition 'p2': duplicate id 'p2' (also a place)
            duplicate-place-id                | 5  | 5  | place 'p1': duplicate id 'p1'
            expression-reaches-java-classes   | 4  | 5  | place 'p1': log: access to Java classes is not allowed ('getClass') (column 5)
            expression-syntax-error           | 8  | 5  | transition 't1': guard: syntax error: parsing error in '&&' (column 8)
            guard-after-actions               | 10 | 7  | transition 't1': 'guard' must come before the actions
            inhibitor-arc-from-transition     | 12 | 5  | arc 't1->p2': an inhibitor arc must go from a place to a transition
            initial-does-not-match-type       | 4  | 5  | variable 'count': initial value 'none' does not match type integer
            malformed-xml                     | 5  | 10 | malformed XML: Unexpected close tag </places>; expected </place>.
            missing-required-attribute        | 12 | 5  | arc: missing required attribute 'to'
            no-place                          | 2  | 1  | net 'BROKEN' has no place
            publish-with-fields-and-data      | 7  | 9  | place 'p1': publish 'say_text' has both fields and data (use one)
            read-arc-from-transition          | 12 | 5  | arc 't1->p2': a read arc must go from a place to a transition
            set-undeclared-variable           | 11 | 5  | transition 't1': set 'result': undeclared variable 'result'
            trigger-with-type-and-timer       | 9  | 7  | transition 't1': 'on' has both type and timer (one trigger each)
            two-guards                        | 10 | 7  | transition 't1' has two guards (at most one 'guard')
            two-triggers                      | 10 | 7  | transition 't1' has two triggers (at most one 'on')
            undeclared-parameter-in-field     | 4  | 5  | place 'p1': publish 'set_goal' field 'x': undeclared parameter 'x' (column 1)
            undeclared-variable-in-guard      | 11 | 5  | transition 't1': guard: undeclared variable 'x' (column 1)
            unknown-attribute                 | 4  | 5  | place 'p1': unknown attribute 'colour' (allowed: final, id, marked, name, x, y)
            unknown-element                   | 5  | 5  | unknown element 'shape' in places
            unknown-name-in-expression        | 8  | 5  | transition 't1': guard: unknown name 'robot' (in scope: params, vars, globals, msg, sender, now, timer, last(...)) (column 1)
            unknown-timer                     | 8  | 5  | transition 't1': on timer 'go': timer is never started (no start-timer 'go' in the net)
            wrong-namespace                   | 2  | 1  | "net: wrong namespace: expected xmlns=""urn:robograph:net:1"" (format version 1), found namespace 'urn:robograph:net:2'"
            """)
    void brokenFileFailsWithExactlyOneProblemAtItsLineAndColumn(String name, int line, int column, String message) {
        Path file = BROKEN.resolve(name + ".net.xml");

        NetFormatException e = catchThrowableOfType(NetFormatException.class, () -> NetReader.read(file));

        assertThat(e).as(file + " must not be valid").isNotNull();
        assertThat(e.problems()).containsExactly(new SourceProblem(file.toString(), line, column, message));
    }

    @Test
    void everyBrokenFileIsCoveredByTheTable() throws IOException {
        List<String> files;
        try (Stream<Path> list = Files.list(BROKEN)) {
            files = list.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".net.xml")).sorted().toList();
        }
        assertThat(files).hasSize(34);
    }

    @Test
    void problemPrintsInGccStyle() {
        Path file = BROKEN.resolve("arc-to-unknown-place.net.xml");

        NetFormatException e = catchThrowableOfType(NetFormatException.class, () -> NetReader.read(file));

        assertThat(e.problems().get(0)).hasToString(file + ":12:5: arc 'a3' refers to unknown place 'gox'");
        assertThat(e).hasMessage(file + ":12:5: arc 'a3' refers to unknown place 'gox'");
    }
}
