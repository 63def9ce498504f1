package org.robograph.systest.tutorial;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.DynamicTest;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestFactory;
import org.junit.jupiter.api.TestInstance;
import org.junit.jupiter.api.io.TempDir;

/**
 * docs/tutorial.md cannot rot: its file blocks ({@code ```xml file=NAME}) are written to a scratch folder, each
 * {@code ```sh} block is run there through the real {@code ./robograph} launcher, as written, and must exit 0
 * (or the block's {@code exit=N}) with every line of the {@code ```output} block after it in its output
 * ({@code ...} matches anything within a line); every option of a {@code ```sh manual} block (long-running or
 * interactive commands) must be in that command's {@code --help}.
 */
@Tag("socket")
@TestInstance(TestInstance.Lifecycle.PER_CLASS)
class TutorialSystemTest {
    private static final Pattern FENCE = Pattern.compile("^```(\\S*)\\s*(.*)$");
    private static final Pattern COMMAND = Pattern.compile("^\\./robograph (\\S+)(.*)$");
    private static final long BLOCK_SECONDS = 150;

    /** A fenced block: its language, its attributes (what follows the language), its text. */
    record Block(String lang, String attrs, String text, int line) {
        boolean is(String l, String attr) {
            return lang.equals(l) && (attr == null ? attrs.isEmpty() : attrs.startsWith(attr));
        }
    }

    /** A {@code sh} block, the exit code it must end with and the output lines it must print. */
    record Run(Block block, int exit, List<String> expected) {
    }

    private final Path root = repositoryRoot();
    private List<Block> blocks;
    @TempDir
    static Path work;

    @BeforeAll
    void readTheTutorialAndMakeTheScratchFolder() throws IOException {
        blocks = blocks(Files.readAllLines(root.resolve("docs/tutorial.md")));
        Path launcher = work.resolve("robograph");
        Files.writeString(launcher, "#!/usr/bin/env bash\nexec \"" + root.resolve("robograph") + "\" \"$@\"\n");
        Files.setPosixFilePermissions(launcher, PosixFilePermissions.fromString("rwxr-xr-x"));
        Files.createSymbolicLink(work.resolve("sim"), root.resolve("sim"));
        for (Block b : blocks) {
            if (b.attrs().startsWith("file=")) {
                Files.writeString(work.resolve(b.attrs().substring("file=".length()).trim()), b.text());
            }
        }
        markBuiltWhenCurrent(root);
    }

    @Test
    void theTutorialRunsTheDemoTheOfflineRunnerAndASimulatedRobot() {
        List<String> commands = runs().stream().map(r -> r.block().text()).toList();
        assertThat(commands).anyMatch(c -> c.startsWith("./robograph demo "))
                .anyMatch(c -> c.contains("./robograph run greet.net.xml") && c.contains("--events"))
                .anyMatch(c -> c.contains("./robograph run greet.net.xml --sim"));
        assertThat(runs()).allSatisfy(r -> assertThat(r.expected()).as(r.block().text()).isNotEmpty());
        assertThat(blocks).filteredOn(b -> b.attrs().startsWith("file=")).extracting(Block::attrs)
                .contains("file=greet.net.xml", "file=greet.events.jsonl");
    }

    @TestFactory
    Stream<DynamicTest> everyShBlockRunsAsWrittenAndPrintsWhatTheTutorialSays() {
        return runs().stream().map(r -> DynamicTest.dynamicTest("line " + r.block().line() + ": " + r.block().text().strip(), () -> {
            Result result = bash(r.block().text());
            assertThat(result.code()).as(result.output()).isEqualTo(r.exit());
            for (String e : r.expected()) {
                assertThat(result.output().lines().anyMatch(l -> matches(l, e))).as("a line like '%s' in:%n%s", e, result.output())
                        .isTrue();
            }
        }));
    }

    @TestFactory
    Stream<DynamicTest> everyOptionOfAManualCommandIsInItsHelp() {
        List<DynamicTest> tests = new ArrayList<>();
        for (Block b : blocks) {
            if (!b.is("sh", "manual")) {
                continue;
            }
            for (String line : b.text().lines().filter(l -> !l.isBlank()).toList()) {
                Matcher m = COMMAND.matcher(line.strip());
                tests.add(DynamicTest.dynamicTest("line " + b.line() + ": " + line.strip(), () -> {
                    assertThat(m.matches()).as("a manual command starts with ./robograph: " + line).isTrue();
                    Result help = bash("./robograph " + m.group(1) + " --help");
                    assertThat(help.code()).as(help.output()).isZero();
                    for (String word : m.group(2).trim().split("\\s+")) {
                        if (word.startsWith("--")) {
                            assertThat(help.output()).as(line).contains(word.split("=")[0]);
                        }
                    }
                }));
            }
        }
        assertThat(tests).hasSizeGreaterThanOrEqualTo(5);
        return tests.stream();
    }

    private List<Run> runs() {
        List<Run> runs = new ArrayList<>();
        for (int i = 0; i < blocks.size(); i++) {
            Block b = blocks.get(i);
            if (!b.lang().equals("sh") || b.attrs().startsWith("manual")) {
                continue;
            }
            int exit = b.attrs().startsWith("exit=") ? Integer.parseInt(b.attrs().substring("exit=".length()).trim()) : 0;
            List<String> expected = i + 1 < blocks.size() && blocks.get(i + 1).lang().equals("output")
                    ? blocks.get(i + 1).text().lines().filter(l -> !l.isBlank()).toList() : List.of();
            runs.add(new Run(b, exit, expected));
        }
        return runs;
    }

    /** Whether {@code line} has the pieces of {@code expected} between its {@code ...}, in order. */
    static boolean matches(String line, String expected) {
        int at = 0;
        for (String piece : expected.split(Pattern.quote("..."), -1)) {
            int found = line.indexOf(piece, at);
            if (found < 0) {
                return false;
            }
            at = found + piece.length();
        }
        return true;
    }

    record Result(int code, String output) {
    }

    private Result bash(String script) throws Exception {
        Path log = Files.createTempFile(work, "block", ".out");
        Process p = new ProcessBuilder("bash", "-euo", "pipefail", "-c", script).directory(work.toFile())
                .redirectErrorStream(true).redirectOutput(log.toFile()).start();
        p.getOutputStream().close();
        if (!p.waitFor(BLOCK_SECONDS, TimeUnit.SECONDS)) {
            p.descendants().forEach(ProcessHandle::destroyForcibly);
            p.destroyForcibly().waitFor();
            return new Result(-1, "timed out after " + BLOCK_SECONDS + " s:\n" + Files.readString(log, StandardCharsets.UTF_8));
        }
        return new Result(p.exitValue(), Files.readString(log, StandardCharsets.UTF_8));
    }

    static List<Block> blocks(List<String> lines) {
        List<Block> blocks = new ArrayList<>();
        for (int i = 0; i < lines.size(); i++) {
            Matcher open = FENCE.matcher(lines.get(i));
            if (!open.matches()) {
                continue;
            }
            StringBuilder text = new StringBuilder();
            int start = i + 1;
            for (i++; i < lines.size() && !lines.get(i).startsWith("```"); i++) {
                text.append(lines.get(i)).append('\n');
            }
            blocks.add(new Block(open.group(1), open.group(2).trim(), text.toString(), start));
        }
        return blocks;
    }

    private static Path repositoryRoot() {
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isRegularFile(p.resolve("robograph")) && Files.isRegularFile(p.resolve("docs/tutorial.md"))) {
                return p;
            }
        }
        throw new IllegalStateException("no repository root (with ./robograph and docs/tutorial.md) above " + Path.of("").toAbsolutePath());
    }

    /**
     * The Maven build running this test has just compiled and packaged the modules; when every module's output is
     * newer than its sources, the launcher's stamp is set (as its own build does) so that the tutorial's first
     * command does not rebuild the whole reactor inside the test. Otherwise the launcher builds, as for a user.
     */
    private static void markBuiltWhenCurrent(Path root) throws IOException {
        Path stamp = root.resolve(".robograph/build.stamp");
        for (String module : new String[] {"nets", "jipc-broker", "dispatch", "robot-agent", "sim", "ide", "src/test"}) {
            Path m = root.resolve(module);
            long sources = Math.max(newest(m.resolve("src/main")), newest(m.resolve("pom.xml")));
            if (sources > newest(m.resolve("target/classes"))) {
                System.err.println("TutorialSystemTest: " + module + " has sources newer than its classes; the launcher will build first");
                return;
            }
        }
        Files.createDirectories(stamp.getParent());
        if (!Files.exists(stamp)) {
            Files.createFile(stamp);
        }
        Files.setLastModifiedTime(stamp, FileTime.fromMillis(System.currentTimeMillis()));
    }

    private static long newest(Path p) throws IOException {
        if (!Files.exists(p)) {
            return 0;
        }
        try (Stream<Path> walk = Files.walk(p)) {
            return walk.filter(Files::isRegularFile).mapToLong(f -> f.toFile().lastModified()).max().orElse(0);
        }
    }
}
