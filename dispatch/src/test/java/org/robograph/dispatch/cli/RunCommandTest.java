package org.robograph.dispatch.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.net.URISyntaxException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.runner.Json;

/** {@code ./robograph run} end to end on files: trace lines, exit codes. */
class RunCommandTest {
    @TempDir
    Path tmp;

    private String out = "";
    private String err = "";

    static Path resource(String name) {
        try {
            return Path.of(RunCommandTest.class.getResource("/RunCommandTest/" + name).toURI());
        } catch (URISyntaxException e) {
            throw new IllegalStateException(e);
        }
    }

    private int run(String... args) {
        PrintStream oldOut = System.out;
        PrintStream oldErr = System.err;
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        ByteArrayOutputStream e = new ByteArrayOutputStream();
        try {
            System.setOut(new PrintStream(o, true, StandardCharsets.UTF_8));
            System.setErr(new PrintStream(e, true, StandardCharsets.UTF_8));
            String[] all = new String[args.length + 1];
            all[0] = "run";
            System.arraycopy(args, 0, all, 1, args.length);
            return DispatchCli.execute(all);
        } finally {
            System.setOut(oldOut);
            System.setErr(oldErr);
            out = o.toString(StandardCharsets.UTF_8);
            err = e.toString(StandardCharsets.UTF_8);
        }
    }

    private List<Map<String, Object>> traceLines() {
        List<Map<String, Object>> lines = new ArrayList<>();
        for (String l : out.split("\n")) {
            if (!l.isBlank()) {
                lines.add(Json.readMap(l));
            }
        }
        return lines;
    }

    private static List<String> kinds(List<Map<String, Object>> lines) {
        return lines.stream().map(l -> l.get("kind") + (l.containsKey("transition") ? ":" + l.get("transition")
                : l.containsKey("type") ? ":" + l.get("type") : "")).toList();
    }

    @Test
    void goPointEndsOkAndTracesEveryHappeningInOrder() {
        int code = run(resource("go_point.net.xml").toString(), "--arg", "x=1.5", "--arg", "y=2",
                "--events", resource("go_point_ok.jsonl").toString(), "--trace", "-");
        assertThat(code).as(err).isZero();
        List<Map<String, Object>> lines = traceLines();
        assertThat(kinds(lines)).containsExactly("started", "published:set_goal", "fired:path",
                "published:follow_path", "fired:stop", "ended");
        assertThat(lines.get(0)).containsEntry("t", 0).containsEntry("id", "main").containsEntry("net", "GO_POINT")
                .containsEntry("marking", List.of("set_goal"));
        assertThat(lines.get(1)).containsEntry("data", Map.of("x", 1.5, "y", 2)).containsEntry("to", null);
        assertThat(lines.get(2)).containsEntry("t", 0.5).containsEntry("marking", List.of("go"));
        assertThat(lines.get(5)).containsEntry("t", 12).containsEntry("status", "ok").containsEntry("result", "reached")
                .containsEntry("error", null);
        assertThat(err).contains("ended ok");
    }

    @Test
    void notEndedByUntilExitsOne() {
        int code = run(resource("go_point.net.xml").toString(), "--arg", "x=1", "--arg", "y=2",
                "--events", resource("go_point_ok.jsonl").toString(), "--until", "5");
        assertThat(code).isEqualTo(1);
        assertThat(err).contains("has not ended by t=5");
    }

    @Test
    void timeoutEndsOkWithTimeoutResultAfterVirtualTime() {
        Path events = tmp.resolve("plan.jsonl");
        write(events, "{\"at\": 1, \"type\": \"navigator_plan\", \"data\": {\"ok\": true}}\n");
        int code = run(resource("go_point.net.xml").toString(), "--arg", "x=1", "--arg", "y=2", "--arg", "timeout=3600",
                "--events", events.toString(), "--trace", "-");
        assertThat(code).isZero();
        assertThat(traceLines()).last().satisfies(l -> assertThat(l).containsEntry("t", 3601).containsEntry("result", "timeout"));
    }

    @Test
    void errorEndExitsOne() {
        Path events = tmp.resolve("bad.jsonl");
        write(events, "{\"at\": 1, \"type\": \"navigator_plan\", \"data\": {}}\n");
        int code = run(resource("go_point.net.xml").toString(), "--arg", "x=1", "--arg", "y=2",
                "--events", events.toString(), "--trace", "-");
        assertThat(code).isEqualTo(1);
        assertThat(traceLines()).last().satisfies(l -> {
            assertThat(l).containsEntry("status", "error");
            assertThat((String) l.get("error")).startsWith("transition 'path'");
        });
    }

    @Test
    void requestsAndCancelsInTheEventsFileQueuePreemptAndAreRefused() {
        int code = run(resource("work.net.xml").toString(), "--arg", "tag=\"main\"", "--nets",
                resource("work.net.xml").getParent().toString(), "--events", resource("preempt.jsonl").toString(),
                "--trace", "-");
        assertThat(code).as(err).isZero();
        List<Map<String, Object>> lines = traceLines();
        assertThat(kinds(lines)).containsSubsequence("started", "started", "suspended", "started", "rejected",
                "fired:done", "ended", "resumed", "published:working", "fired:done", "ended", "fired:done", "ended");
        assertThat(lines).filteredOn(l -> l.get("kind").equals("suspended")).singleElement()
                .satisfies(l -> assertThat(l).containsEntry("id", "low").containsEntry("t", 2));
        assertThat(lines).filteredOn(l -> l.get("kind").equals("rejected")).singleElement()
                .satisfies(l -> assertThat((String) l.get("reason")).contains("not the owner"));
    }

    @Test
    void traceGoesToAFile() throws Exception {
        Path trace = tmp.resolve("trace.jsonl");
        int code = run(resource("go_point.net.xml").toString(), "--arg", "x=1", "--arg", "y=2",
                "--events", resource("go_point_ok.jsonl").toString(), "--trace", trace.toString());
        assertThat(code).isZero();
        assertThat(Files.readAllLines(trace)).hasSize(6).allSatisfy(l -> assertThat(l).startsWith("{\"t\":"));
    }

    @Test
    void argValuesAreJsonWhenTheyParseElseStrings() {
        assertThat(RunCommand.parseArgs(List.of("a=1", "b=hello", "c=[1,2]", "d={\"k\":true}", "e=\"quoted\"", "f=null")))
                .containsEntry("a", 1).containsEntry("b", "hello").containsEntry("c", List.of(1, 2))
                .containsEntry("d", Map.of("k", true)).containsEntry("e", "quoted").containsEntry("f", null);
    }

    @Test
    void missingParameterIsInvalidInput() {
        assertThat(run(resource("go_point.net.xml").toString(), "--arg", "x=1")).isEqualTo(2);
        assertThat(err).contains("'y'");
    }

    @Test
    void brokenNetFileIsInvalidInput() {
        assertThat(run(resource("broken.net.xml").toString())).isEqualTo(2);
        assertThat(err).contains("broken.net.xml");
    }

    @Test
    void badEventsLineIsInvalidInputNamingTheLine() {
        Path events = tmp.resolve("e.jsonl");
        write(events, "{\"at\": 1, \"type\": \"x\"}\n{not json\n");
        assertThat(run(resource("go_point.net.xml").toString(), "--arg", "x=1", "--arg", "y=2", "--events",
                events.toString())).isEqualTo(2);
        assertThat(err).contains("e.jsonl:2");
    }

    @Test
    void unknownOptionIsAUsageError() {
        assertThat(run("--bogus")).isEqualTo(2);
    }

    private static void write(Path p, String text) {
        try {
            Files.writeString(p, text);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }
}
