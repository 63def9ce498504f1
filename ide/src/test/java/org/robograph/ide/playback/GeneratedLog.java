package org.robograph.ide.playback;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/**
 * A large log for timing: {@code events} status lines of four RING instances (marking and vars on every
 * line). Run as a main to make one for {@code ./robograph ide --play FILE --time-open}:
 * {@code java -cp ide/target/test-classes:... org.robograph.ide.playback.GeneratedLog FILE 1000000}.
 */
public final class GeneratedLog {
    static final String[] PLACES = {"set_goal", "go", "end"};

    private GeneratedLog() {
    }

    public static void main(String[] args) throws IOException {
        write(Path.of(args[0]), args.length > 1 ? Integer.parseInt(args[1]) : 1_000_000);
    }

    public static void write(Path file, int events) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write("<?xml version=\"1.0\" encoding=\"UTF-8\"?><dispatcher-log xmlns=\"urn:robograph:log:1\" version=\"1\" "
                    + "dispatcher=\"r1/dispatch\" opened=\"2026-12-14T00:00:00Z\" part=\"1\">\n");
            w.write("<net wall=\"2026-12-14T00:00:00Z\" name=\"RING\" hash=\"0123456789abcdef\">&lt;net/&gt;</net>\n");
            for (int e = 0; e < events; e++) {
                int inst = e % 4;
                int step = e / 4;
                String kind = step == 0 ? "started" : "fired";
                w.write("<status wall=\"2026-12-14T00:00:00Z\" seq=\"" + (e + 1) + "\" time=\"" + (e / 100) + "\" kind=\""
                        + kind + "\" id=\"i" + inst + "\" net=\"RING\"" + (step == 0 ? "" : " transition=\"t" + step % 3 + "\"")
                        + " marking=\"[&quot;" + PLACES[step % 3] + "&quot;]\" vars=\"{&quot;n&quot;:" + step + "}\"/>\n");
            }
        }
    }
}
