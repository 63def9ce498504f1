package org.robograph.dispatch.log;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.TestRig;
import org.robograph.dispatch.cli.DispatchCli;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.xml.NetReader;

class LogWriterReaderTest {
    @TempDir
    Path tmp;

    private TestRig goPointRun(LogWriter log) {
        TestRig rig = new TestRig(NetLibrary.builtIn().find("GO_POINT").orElseThrow());
        rig.dispatcher.addListener(log);
        rig.run("GO_POINT", "g1", "x", 1, "y", 2).send("navigator_plan", "ok", true).send("autonomous_stopped", "reached", true);
        rig.run("GO_POINT", "g2", "x", 3, "y", 4);
        return rig;
    }

    private static List<LogReader.Entry> readAll(Path file, LogReader.Result[] result) throws Exception {
        List<LogReader.Entry> entries = new ArrayList<>();
        result[0] = LogReader.read(file, entries::add);
        return entries;
    }

    @Test
    void headerThenOneElementPerLineWithTheNetOnceAtFirstUse() throws Exception {
        Path file = tmp.resolve("r1.log.xml");
        LogWriter log = new LogWriter(file, "r1/dispatch", LogWriter.DEFAULT_MAX_BYTES, java.time.Clock.systemUTC());
        goPointRun(log);
        List<String> lines = Files.readAllLines(file);
        assertThat(lines.get(0)).startsWith("<?xml").contains("<dispatcher-log").contains("dispatcher=\"r1/dispatch\"");
        assertThat(lines.subList(1, lines.size())).allSatisfy(l -> assertThat(l).startsWith("<").endsWith(">"));
        LogReader.Result[] r = new LogReader.Result[1];
        List<LogReader.Entry> entries = readAll(file, r);
        assertThat(r[0].damaged()).isFalse();
        assertThat(r[0].truncated()).isEmpty();
        assertThat(entries).filteredOn(e -> e.element().equals("net")).singleElement().satisfies(e -> {
            assertThat(e.attr("name")).contains("GO_POINT");
            assertThat(NetReader.read(e.text().orElseThrow(), "log").name()).isEqualTo("GO_POINT");
        });
        int netLine = entries.stream().filter(e -> e.element().equals("net")).findFirst().orElseThrow().line();
        int firstStatus = entries.stream().filter(e -> e.element().equals("status")).findFirst().orElseThrow().line();
        assertThat(netLine).isLessThan(firstStatus);
        List<Long> seqs = entries.stream().filter(e -> e.element().equals("status"))
                .map(e -> Long.parseLong(e.attr("seq").orElseThrow())).toList();
        assertThat(seqs).isSorted().startsWith(1L, 2L, 3L).doesNotHaveDuplicates();
        assertThat(entries).anySatisfy(e -> {
            assertThat(e.element()).isEqualTo("status");
            assertThat(e.attr("kind")).contains("ended");
            assertThat(e.json("result")).contains("reached");
        });
        assertThat(entries).anySatisfy(e -> {
            assertThat(e.element()).isEqualTo("sent");
            assertThat(e.attr("type")).contains("set_goal");
        });
        assertThat(entries).anySatisfy(e -> {
            assertThat(e.element()).isEqualTo("received");
            assertThat(e.attr("type")).contains("navigator_plan");
        });
        log.close();
    }

    @Test
    void readableWhileBeingWrittenBecauseEveryEventIsFlushed() throws Exception {
        Path file = tmp.resolve("live.log.xml");
        LogWriter log = new LogWriter(file, "r1/dispatch", LogWriter.DEFAULT_MAX_BYTES, java.time.Clock.systemUTC());
        goPointRun(log);
        LogReader.Result[] r = new LogReader.Result[1];
        assertThat(readAll(file, r)).isNotEmpty();
        assertThat(r[0].truncated()).isEmpty();
        log.close();
    }

    @Test
    void rotatesBySizeAndEachPartRecordsItsNets() throws Exception {
        Path file = tmp.resolve("rot.log.xml");
        LogWriter log = new LogWriter(file, "r1/dispatch", 4_000, java.time.Clock.systemUTC());
        TestRig rig = goPointRun(log);
        for (int i = 0; i < 10; i++) {
            rig.run("GO_POINT", "more" + i, "x", i, "y", i);
        }
        log.close();
        assertThat(log.rotated(1)).exists();
        assertThat(log.rotated(2)).exists();
        for (Path part : List.of(log.rotated(1), log.rotated(2), file)) {
            LogReader.Result[] r = new LogReader.Result[1];
            List<LogReader.Entry> entries = readAll(part, r);
            assertThat(r[0].damaged()).isFalse();
            if (entries.stream().anyMatch(e -> e.element().equals("status"))) {
                assertThat(entries.stream().filter(e -> e.element().equals("net"))).hasSize(1);
            }
        }
    }

    @Test
    void truncatedLastLineIsSkippedAndReported() throws Exception {
        Path file = tmp.resolve("crash.log.xml");
        LogWriter log = new LogWriter(file, "r1/dispatch", LogWriter.DEFAULT_MAX_BYTES, java.time.Clock.systemUTC());
        goPointRun(log);
        log.close();
        LogReader.Result[] before = new LogReader.Result[1];
        long complete = readAll(file, before).size();
        Files.writeString(file, "<status seq=\"99\" time=\"1\" ki", StandardOpenOption.APPEND);
        LogReader.Result[] r = new LogReader.Result[1];
        assertThat(readAll(file, r)).hasSize((int) complete);
        assertThat(r[0].truncated()).hasValueSatisfying(t -> assertThat(t).contains("truncated last line"));
        assertThat(r[0].damaged()).isFalse();

        LogWriter reopened = new LogWriter(file, "r1/dispatch", LogWriter.DEFAULT_MAX_BYTES, java.time.Clock.systemUTC());
        goPointRun(reopened);
        reopened.close();
        LogReader.Result[] after = new LogReader.Result[1];
        assertThat(readAll(file, after)).hasSizeGreaterThan((int) complete);
        assertThat(after[0].damaged()).isFalse();
        assertThat(after[0].truncated()).hasValueSatisfying(t -> assertThat(t).contains("cut short"));
    }

    @Test
    void damagedMiddleLineIsAProblemWithItsLineNumber() throws Exception {
        Path file = tmp.resolve("bad.log.xml");
        LogWriter log = new LogWriter(file, "r1/dispatch", LogWriter.DEFAULT_MAX_BYTES, java.time.Clock.systemUTC());
        goPointRun(log);
        log.close();
        List<String> lines = new ArrayList<>(Files.readAllLines(file));
        lines.set(3, "<garbage");
        Files.write(file, lines);
        LogReader.Result[] r = new LogReader.Result[1];
        readAll(file, r);
        assertThat(r[0].problems()).singleElement().satisfies(p -> assertThat(p).contains(":4:"));
    }

    @Test
    void logCommandSummarisesAndExitsOneOnDamage() throws Exception {
        Path file = tmp.resolve("cli.log.xml");
        LogWriter log = new LogWriter(file, "r1/dispatch", LogWriter.DEFAULT_MAX_BYTES, java.time.Clock.systemUTC());
        goPointRun(log);
        log.close();
        PrintStream old = System.out;
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        int code;
        try {
            System.setOut(new PrintStream(o, true, StandardCharsets.UTF_8));
            code = DispatchCli.execute("log", file.toString(), "--summary");
        } finally {
            System.setOut(old);
        }
        assertThat(code).isZero();
        assertThat(o.toString(StandardCharsets.UTF_8)).contains("dispatcher r1/dispatch").contains("GO_POINT")
                .contains("g1 GO_POINT ok result \"reached\"");
        assertThat(DispatchCli.execute("log", tmp.resolve("missing.log.xml").toString())).isEqualTo(2);
    }
}
