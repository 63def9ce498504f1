package org.robograph.nets.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import picocli.CommandLine;

class NetsCliTest {
    @TempDir
    Path dir;

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cli = NetsCli.commandLine();
        cli.setOut(new PrintWriter(out, true));
        cli.setErr(new PrintWriter(err, true));
        return cli.execute(args);
    }

    private static long libraryFiles() {
        try (var files = java.nio.file.Files.list(java.nio.file.Path.of("library"))) {
            return files.filter(f -> f.toString().endsWith(".net.xml")).count();
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    @Test
    void validateAcceptsTheWholeLibrary() {
        assertThat(run("validate", "library")).isZero();
        assertThat(out.toString()).contains(libraryFiles() + " files valid");
        assertThat(err.toString()).isEmpty();
    }

    @Test
    void validatePrintsGccStyleProblemsAndExitsOne() {
        String file = "src/test/resources/broken/arc-to-unknown-place.net.xml";

        assertThat(run("validate", "library", file)).isEqualTo(1);
        assertThat(err.toString()).startsWith(file + ":12:5: arc 'a3' refers to unknown place 'gox'\n")
                .contains("1 of " + (libraryFiles() + 1) + " files invalid");
    }

    @Test
    void validateOfTheBrokenFolderReportsEveryFile() {
        assertThat(run("validate", "src/test/resources/broken")).isEqualTo(1);
        assertThat(err.toString().lines().filter(l -> l.matches(".*\\.net\\.xml:\\d+:\\d+: .*"))).hasSize(34);
    }

    @Test
    void validateOfAMissingFileIsAUsageError() {
        assertThat(run("validate", "no/such.net.xml")).isEqualTo(2);
        assertThat(err.toString()).contains("no such file or directory: no/such.net.xml");
    }

    @Test
    void validateWithoutArgumentsIsAUsageError() {
        assertThat(run("validate")).isEqualTo(2);
    }

    @Test
    void formatRewritesAFileInCanonicalForm() throws IOException {
        Path file = dir.resolve("n.net.xml");
        Files.writeString(file, "<net xmlns='urn:robograph:net:1' name='N'><places><place id='p' marked='true'/></places></net>");

        assertThat(run("format", file.toString())).isZero();

        assertThat(Files.readString(file)).isEqualTo("""
                <?xml version="1.0" encoding="UTF-8"?>
                <net xmlns="urn:robograph:net:1" name="N">
                  <places>
                    <place id="p" name="p" marked="true"/>
                  </places>
                </net>
                """);
        assertThat(out.toString()).contains("formatted " + file);
    }

    @Test
    void formatCheckReportsWithoutRewriting() throws IOException {
        Path file = dir.resolve("n.net.xml");
        String original = "<net xmlns='urn:robograph:net:1' name='N'><places><place id='p'/></places></net>";
        Files.writeString(file, original);

        assertThat(run("format", "--check", file.toString())).isEqualTo(1);

        assertThat(Files.readString(file)).isEqualTo(original);
        assertThat(err.toString()).contains(file + ": not in canonical form");
    }

    @Test
    void formatCheckAcceptsTheLibrary() {
        assertThat(run("format", "--check", "library")).isZero();
    }

    @Test
    void formatLeavesAnInvalidFileAloneAndExitsOne() throws IOException {
        Path file = dir.resolve("bad.net.xml");
        String original = "<net xmlns='urn:robograph:net:1' name='N'><places/></net>";
        Files.writeString(file, original);

        assertThat(run("format", file.toString())).isEqualTo(1);

        assertThat(Files.readString(file)).isEqualTo(original);
        assertThat(err.toString()).contains(file + ":1:1: net 'N' has no place");
    }

    @Test
    void validatePrintsWarningsButStillSucceeds() throws IOException {
        Path file = dir.resolve("w.net.xml");
        Files.writeString(file, """
                <net xmlns="urn:robograph:net:1" name="W">
                  <places>
                    <place id="p" marked="true"/>
                    <place id="q"/>
                  </places>
                </net>
                """);

        assertThat(run("validate", file.toString())).isZero();
        assertThat(err.toString()).isEqualTo(file + ":4:5: warning: place 'q' can never be marked: "
                + "it is not marked initially and no transition leads to it\n");
    }

    @Test
    void noCommandIsAUsageError() {
        assertThat(run()).isEqualTo(2);
    }
}
