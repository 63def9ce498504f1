package org.robograph.ide.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Properties;
import org.junit.jupiter.api.Test;
import org.robograph.ide.app.Mode;
import org.robograph.ide.app.StartOptions;
import picocli.CommandLine;

class IdeCliTest {

    static Properties linux() {
        Properties p = new Properties();
        p.setProperty("os.name", "Linux");
        return p;
    }

    @Test
    void noDisplayOnLinuxIsAClearProblem() {
        assertThat(DisplayCheck.problem(Map.of(), linux())).get().asString()
                .contains("no display").contains("DISPLAY").contains("xvfb-run");
    }

    @Test
    void anX11OrWaylandDisplayIsEnough() {
        assertThat(DisplayCheck.problem(Map.of("DISPLAY", ":0"), linux())).isEmpty();
        assertThat(DisplayCheck.problem(Map.of("WAYLAND_DISPLAY", "wayland-0"), linux())).isEmpty();
    }

    @Test
    void monocleNeedsNoDisplay() {
        Properties p = linux();
        p.setProperty("glass.platform", "Monocle");
        assertThat(DisplayCheck.problem(Map.of(), p)).isEmpty();
    }

    @Test
    void monitorAndPlayAreAvailableWithoutNotes() {
        StartOptions o = new StartOptions(Optional.empty(), Optional.of("localhost:7000"),
                List.of(Path.of("a.log.xml")), Optional.empty());
        assertThat(IdeCli.notes(o)).isEmpty();
        assertThat(o.initialMode()).isEqualTo(Mode.MONITOR);
        assertThat(StartOptions.none().initialMode()).isEqualTo(Mode.EDITOR);
    }

    @Test
    void badMonitorAddressIsAUsageError() {
        StringWriter err = new StringWriter();
        int code = new CommandLine(new IdeCli(new PrintWriter(err, true))).execute("--monitor", "nonsense");
        assertThat(code).isEqualTo(2);
        assertThat(err.toString()).contains("HOST:PORT");
    }

    @Test
    void missingFileIsReported() {
        StringWriter err = new StringWriter();
        int code = new CommandLine(new IdeCli(new PrintWriter(err, true))).execute("no/such.net.xml");
        assertThat(code).isEqualTo(1);
        assertThat(err.toString()).contains("no such file");
    }

    @Test
    void missingLogToPlayIsReported() {
        StringWriter err = new StringWriter();
        int code = new CommandLine(new IdeCli(new PrintWriter(err, true))).execute("--play", "no/such.log.xml");
        assertThat(code).isEqualTo(1);
        assertThat(err.toString()).contains("no such log").contains("no/such.log.xml");
    }

    @Test
    void timeOpenPrintsOpenAndSeekTimesWithoutAWindow(@org.junit.jupiter.api.io.TempDir Path tmp) throws Exception {
        Path log = tmp.resolve("small.log.xml");
        org.robograph.ide.playback.GeneratedLog.write(log, 5000);
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = new CommandLine(new IdeCli(new PrintWriter(out, true), new PrintWriter(err, true)))
                .execute("--play", log.toString(), "--time-open");
        assertThat(code).as(err.toString()).isZero();
        assertThat(out.toString()).contains("5000 events opened in").contains("200 random seeks");
    }

    @Test
    void timeOpenWithoutLogsIsAUsageError() {
        StringWriter err = new StringWriter();
        int code = new CommandLine(new IdeCli(new PrintWriter(new StringWriter()), new PrintWriter(err, true)))
                .execute("--time-open");
        assertThat(code).isEqualTo(2);
        assertThat(err.toString()).contains("--play");
    }
}
