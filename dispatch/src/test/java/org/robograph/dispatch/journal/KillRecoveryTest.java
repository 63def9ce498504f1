package org.robograph.dispatch.journal;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.List;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.Predicate;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.dispatch.runner.Json;

/** A dispatcher JVM killed with {@code destroyForcibly} (SIGKILL) and restarted resumes its task. */
@Tag("process")
class KillRecoveryTest {
    private static final Duration DEADLINE = Duration.ofSeconds(30);

    @TempDir
    Path journal;

    private Process process;

    @AfterEach
    void stop() {
        if (process != null) {
            process.destroyForcibly();
        }
    }

    private final class Child {
        final Process p;
        final BlockingQueue<Map<String, Object>> lines = new LinkedBlockingQueue<>();
        final Writer in;

        Child() throws IOException {
            String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
            p = new ProcessBuilder(java, "-Xshare:auto", "-XX:TieredStopAtLevel=1", "-cp", System.getProperty("java.class.path"),
                    StdioDispatcherMain.class.getName(), journal.toString())
                    .redirectError(ProcessBuilder.Redirect.INHERIT).start();
            process = p;
            in = new java.io.OutputStreamWriter(p.getOutputStream(), StandardCharsets.UTF_8);
            Thread reader = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(new InputStreamReader(p.getInputStream(), StandardCharsets.UTF_8))) {
                    String l;
                    while ((l = r.readLine()) != null) {
                        if (l.startsWith("{")) {
                            lines.add(Json.readMap(l));
                        }
                    }
                } catch (IOException e) {
                    // the process died: the test's deadlines report it
                }
            });
            reader.setDaemon(true);
            reader.start();
        }

        void send(String type, Map<String, Object> data, String to) throws IOException {
            Map<String, Object> m = new java.util.LinkedHashMap<>();
            m.put("type", type);
            m.put("from", "r1/test");
            m.put("to", to);
            m.put("data", data);
            in.write(Json.write(m) + "\n");
            in.flush();
        }

        Map<String, Object> await(String what, Predicate<Map<String, Object>> p) throws InterruptedException {
            Instant end = Instant.now().plus(DEADLINE);
            while (Instant.now().isBefore(end)) {
                Map<String, Object> m = lines.poll(100, TimeUnit.MILLISECONDS);
                if (m != null && p.test(m)) {
                    return m;
                }
            }
            throw new AssertionError("no " + what + " within " + DEADLINE);
        }

        Map<String, Object> awaitType(String type) throws InterruptedException {
            return await(type, m -> type.equals(m.get("type")));
        }
    }

    private void awaitJournal(Predicate<String> p) throws Exception {
        Path f = journal.resolve(Journal.FILE);
        Instant end = Instant.now().plus(DEADLINE);
        while (Instant.now().isBefore(end)) {
            if (Files.exists(f) && p.test(Files.readString(f))) {
                return;
            }
            TimeUnit.MILLISECONDS.sleep(20);
        }
        throw new AssertionError("journal never matched");
    }

    @Test
    void killedDispatcherResumesItsTaskReRunningEntryActions() throws Exception {
        Child first = new Child();
        assertThat(first.awaitType("ready")).containsEntry("restored", 0);
        first.send("Run_Petri_Net", Map.of("net", "GO_POINT", "id", "g", "args", Map.of("x", 1, "y", 2, "timeout", 600)),
                "r1/dispatch");
        assertThat(first.awaitType("set_goal").get("data")).isEqualTo(Map.of("x", 1, "y", 2));
        first.send("navigator_plan", Map.of("ok", true), null);
        first.awaitType("follow_path");
        awaitJournal(j -> j.contains("\"marking\":[\"go\"]"));

        first.p.destroyForcibly();
        assertThat(first.p.waitFor(30, TimeUnit.SECONDS)).isTrue();

        Child second = new Child();
        second.awaitType("follow_path");
        second.await("ready", m -> "ready".equals(m.get("type")) && Integer.valueOf(1).equals(m.get("restored")));
        second.send("autonomous_stopped", Map.of("reached", true), null);
        Map<String, Object> end = second.awaitType("End_Petri_Net");
        assertThat(end.get("to")).isEqualTo("r1/test");
        @SuppressWarnings("unchecked")
        Map<String, Object> endData = (Map<String, Object>) end.get("data");
        assertThat(endData).containsEntry("id", "g").containsEntry("status", "ok")
                .containsEntry("result", "reached");
        awaitJournal(j -> j.contains("\"instances\":[]"));
        assertThat(List.of(second.p.isAlive())).containsExactly(true);
    }
}
