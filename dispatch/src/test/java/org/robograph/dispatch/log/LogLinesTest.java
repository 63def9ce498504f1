package org.robograph.dispatch.log;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayInputStream;
import java.nio.charset.StandardCharsets;
import org.junit.jupiter.api.Test;

class LogLinesTest {
    private static LogLines lines(String s) {
        return new LogLines(new ByteArrayInputStream(s.getBytes(StandardCharsets.UTF_8)));
    }

    @Test
    void eachLineHasItsByteOffsetLengthAndNumber() throws Exception {
        LogLines l = lines("<a/>\n<bé x=\"1\"/>\n<c/>");
        assertThat(l.next()).isTrue();
        assertThat(l.offset()).isZero();
        assertThat(l.length()).isEqualTo(4);
        assertThat(l.next()).isTrue();
        assertThat(l.offset()).isEqualTo(5);
        assertThat(l.length()).isEqualTo(12); // é is two bytes
        assertThat(l.number()).isEqualTo(2);
        assertThat(l.newline()).isTrue();
        assertThat(l.text()).isEqualTo("<bé x=\"1\"/>");
        assertThat(l.next()).isTrue();
        assertThat(l.newline()).isFalse();
        assertThat(l.next()).isFalse();
    }

    @Test
    void attributesAreFoundByBytesAndUnescaped() throws Exception {
        LogLines l = lines("<status wall=\"w\" time=\"12.25\" kind=\"fired\" marking=\"[&quot;go&quot;]\" xtime=\"9\"/>\n");
        l.next();
        assertThat(l.isElement("status")).isTrue();
        assertThat(l.isElement("stat")).isFalse();
        assertThat(l.attribute("marking")).contains("[\"go\"]");
        assertThat(l.attribute("kind")).contains("fired");
        assertThat(l.attribute("transition")).isEmpty();
        assertThat(l.number("time")).isEqualTo(12.25);
        assertThat(l.number("seq")).isNaN();
    }

    @Test
    void numbersOutsideThePlainFormAreParsedExactly() throws Exception {
        LogLines l = lines("<status time=\"-1.5E3\" seq=\"7\"/>\n");
        l.next();
        assertThat(l.number("time")).isEqualTo(-1500.0);
        assertThat(l.number("seq")).isEqualTo(7.0);
    }

    @Test
    void aLineLongerThanTheBufferIsOneLine() throws Exception {
        String big = "<net>" + "x".repeat(200_000) + "</net>";
        LogLines l = lines(big + "\n<a/>\n");
        l.next();
        assertThat(l.length()).isEqualTo(big.length());
        assertThat(l.looksComplete()).isTrue();
        l.next();
        assertThat(l.offset()).isEqualTo(big.length() + 1);
    }

    @Test
    void aCutLineDoesNotLookComplete() throws Exception {
        LogLines l = lines("  \n<status time=\"1");
        l.next();
        assertThat(l.blank()).isTrue();
        l.next();
        assertThat(l.looksComplete()).isFalse();
        assertThat(l.newline()).isFalse();
    }

    @Test
    void aLineReadByOffsetIsLookedAtTheSameWay() {
        LogLines l = LogLines.of("<status id=\"i1\" kind=\"ended\"/>".getBytes(StandardCharsets.UTF_8));
        assertThat(l.isElement("status")).isTrue();
        assertThat(l.attribute("id")).contains("i1");
        assertThat(l.attribute("kind")).contains("ended");
    }

    @Test
    void attributesAreComparedAndHashedWithoutDecoding() {
        LogLines l = LogLines.of("<status id=\"i1\" kind=\"fired\" net=\"N\"/>".getBytes(StandardCharsets.UTF_8));
        assertThat(l.attributeIs("kind", "fired")).isTrue();
        assertThat(l.attributeIs("kind", "fire")).isFalse();
        assertThat(l.attributeIs("transition", "fired")).isFalse();
        LogLines other = LogLines.of("<status net=\"N\" id=\"i1\"/>".getBytes(StandardCharsets.UTF_8));
        assertThat(l.attributeHash("id")).isEqualTo(other.attributeHash("id")).isNotEqualTo(l.attributeHash("net"));
    }

    @Test
    void repeatedRawValuesComeFromThePool() {
        java.util.Map<Integer, String> pool = new java.util.HashMap<>();
        String first = LogLines.of("<status marking=\"[&quot;go&quot;]\"/>".getBytes(StandardCharsets.UTF_8))
                .rawAttribute("marking", pool).orElseThrow();
        String again = LogLines.of("<status id=\"x\" marking=\"[&quot;go&quot;]\"/>".getBytes(StandardCharsets.UTF_8))
                .rawAttribute("marking", pool).orElseThrow();
        assertThat(again).isSameAs(first).isEqualTo("[&quot;go&quot;]");
        assertThat(LogLines.unescape(first)).isEqualTo("[\"go\"]");
        assertThat(LogLines.of("<status marking=\"[]\"/>".getBytes(StandardCharsets.UTF_8)).rawAttribute("marking", pool))
                .contains("[]");
    }
}
