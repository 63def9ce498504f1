package org.robograph.dispatch.log;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import javax.xml.stream.XMLStreamException;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** The hand parser of the writer's lines agrees with StAX, and leaves anything else to StAX. */
class LineParserTest {
    @ParameterizedTest
    @ValueSource(strings = {
            "<status wall=\"w\" seq=\"1\" time=\"0\" kind=\"started\" marking=\"[&quot;a&quot;]\"/>",
            "<log wall=\"w\" id=\"i\" net=\"N\">two&#10;lines &amp; &lt;tags&gt; &#x41;</log>",
            "<net wall=\"w\" name=\"N\" hash=\"h\">&lt;net name=&quot;N&quot;/&gt;</net>",
            "<reopened wall=\"w\"/>",
            "<sent wall=\"w\" type=\"say\" data=\"{&quot;text&quot;:&quot;tab&#9;x&quot;}\"/>",
            "<net wall=\"w\" name=\"N\"></net>"})
    void agreesWithStax(String line) throws Exception {
        LogReader.Entry fast = LineParser.parse(3, line);
        assertThat(fast).isNotNull();
        assertThat(fast).isEqualTo(LogReader.parseStax(3, line));
    }

    @ParameterizedTest
    @ValueSource(strings = {
            "<status a='1'/>",
            "<status  a=\"1\"/>",
            "<status a=\"&bogus;\"/>",
            "<log>x<b/></log>",
            "<status a=\"1\" a=\"2\"/>"})
    void leavesOtherFormsToStax(String line) {
        assertThat(LineParser.parse(1, line)).isNull();
    }

    @ParameterizedTest
    @ValueSource(strings = {"<status a=\"&bogus;\"/>", "<log>x<b/></log>", "<status a=\"1", "<status a=\"1\" a=\"2\"/>"})
    void malformedLinesStillFailWithStaxsReason(String line) {
        assertThatThrownBy(() -> LogReader.parseLine(1, line))
                .isInstanceOfAny(XMLStreamException.class, IllegalArgumentException.class);
    }

    @ParameterizedTest
    @ValueSource(strings = {"<status a='1'/>", "<status  a=\"1\"/>"})
    void otherWellFormedLinesAreReadByStax(String line) throws Exception {
        assertThat(LogReader.parseLine(1, line).attr("a")).contains("1");
    }
}
