package org.robograph.nets.xml;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.catchThrowableOfType;

import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Hostile input is refused with a clear problem, without reading files, expanding entities or exhausting memory. */
class HostileXmlTest {
    @TempDir
    Path dir;

    private static SourceProblem onlyProblem(Runnable read) {
        NetFormatException e = catchThrowableOfType(NetFormatException.class, read::run);
        assertThat(e).as("hostile input must be refused").isNotNull();
        assertThat(e.problems()).hasSize(1);
        return e.problems().get(0);
    }

    @Test
    void externalEntityReferringToALocalFileIsRefusedAndNothingIsRead() throws Exception {
        Path secret = Files.writeString(dir.resolve("secret.txt"), "TOP-SECRET");
        String xml = "<?xml version=\"1.0\"?>\n<!DOCTYPE net [ <!ENTITY xxe SYSTEM \"" + secret.toUri() + "\"> ]>\n"
                + "<net xmlns=\"urn:robograph:net:1\" name=\"N\"><description>&xxe;</description>"
                + "<places><place id=\"p\"/></places></net>";

        SourceProblem p = onlyProblem(() -> NetReader.read(xml, "xxe.net.xml"));

        assertThat(p.line()).isEqualTo(2);
        assertThat(p.message()).contains("DOCTYPE is not allowed").doesNotContain("TOP-SECRET");
    }

    @Test
    void externalDtdIsRefused() {
        String xml = "<?xml version=\"1.0\"?>\n<!DOCTYPE net SYSTEM \"http://127.0.0.1:9/net.dtd\">\n"
                + "<net xmlns=\"urn:robograph:net:1\" name=\"N\"><places><place id=\"p\"/></places></net>";

        assertThat(onlyProblem(() -> NetReader.read(xml, "dtd.net.xml")).message()).contains("DOCTYPE is not allowed");
    }

    @Test
    void billionLaughsIsRefusedBeforeAnyExpansion() {
        StringBuilder xml = new StringBuilder("<?xml version=\"1.0\"?>\n<!DOCTYPE net [\n <!ENTITY lol \"lol\">\n");
        for (int i = 1; i <= 9; i++) {
            xml.append(" <!ENTITY lol").append(i).append(" \"").append(("&lol" + (i == 1 ? "" : i - 1) + ";").repeat(10))
                    .append("\">\n");
        }
        xml.append("]>\n<net xmlns=\"urn:robograph:net:1\" name=\"N\"><description>&lol9;</description></net>");

        assertThat(onlyProblem(() -> NetReader.read(xml.toString(), "lol.net.xml")).message())
                .contains("DOCTYPE is not allowed");
    }

    @Test
    void undeclaredEntityReferenceIsMalformed() {
        String xml = "<net xmlns=\"urn:robograph:net:1\" name=\"N\"><description>&xxe;</description></net>";

        assertThat(onlyProblem(() -> NetReader.read(xml, "e.net.xml")).message()).startsWith("malformed XML:");
    }

    @Test
    void oversizedStringIsRefusedWithoutParsing() {
        String xml = "<net xmlns=\"urn:robograph:net:1\" name=\"N\"><description>"
                + "x".repeat(NetReader.MAX_FILE_BYTES) + "</description></net>";

        assertThat(onlyProblem(() -> NetReader.read(xml, "big.net.xml")))
                .isEqualTo(new SourceProblem("big.net.xml", 1, 1, "file is larger than 16 MiB; refused"));
    }

    @Test
    void oversizedStreamIsRefusedAfterReadingOnlyTheLimit() {
        InputStream endless = new InputStream() {
            @Override
            public int read() {
                return ' ';
            }
        };

        assertThat(onlyProblem(() -> NetReader.read(endless, "stream")).message()).contains("larger than 16 MiB");
    }

    @Test
    void oversizedFileIsRefused() throws Exception {
        Path big = dir.resolve("big.net.xml");
        try (var channel = Files.newByteChannel(big, java.nio.file.StandardOpenOption.CREATE_NEW,
                java.nio.file.StandardOpenOption.WRITE)) {
            channel.position(NetReader.MAX_FILE_BYTES + 1L);
            channel.write(java.nio.ByteBuffer.wrap(new byte[] {' '}));
        }

        assertThat(onlyProblem(() -> NetReader.read(big)).message()).contains("larger than 16 MiB");
    }

    @Test
    void deepNestingIsRefused() {
        String xml = "<net xmlns=\"urn:robograph:net:1\" name=\"N\">" + "<a>".repeat(100) + "</a>".repeat(100) + "</net>";

        SourceProblem p = onlyProblem(() -> NetReader.read(xml, "deep.net.xml"));

        assertThat(p.message()).startsWith("malformed XML:").containsIgnoringCase("depth");
    }

    @Test
    void tooManyAttributesAreRefused() {
        StringBuilder attrs = new StringBuilder();
        for (int i = 0; i < 100; i++) {
            attrs.append(" a").append(i).append("=\"x\"");
        }
        String xml = "<net xmlns=\"urn:robograph:net:1\" name=\"N\"><places><place id=\"p\"" + attrs + "/></places></net>";

        assertThat(onlyProblem(() -> NetReader.read(xml, "attrs.net.xml")).message()).startsWith("malformed XML:");
    }
}
