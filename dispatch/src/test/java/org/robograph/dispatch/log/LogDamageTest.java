package org.robograph.dispatch.log;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** The damage rules every reader of a log shares. */
class LogDamageTest {
    @Test
    void aCutLastLineStopsReadingAndIsTruncated() {
        LogDamage d = new LogDamage("r1.log.xml");
        assertThat(d.unreadable(7, 12, false, "incomplete")).isFalse();
        d.finish();
        assertThat(d.truncated()).contains("r1.log.xml:7: truncated last line (12 characters) skipped");
        assertThat(d.problems()).isEmpty();
    }

    @Test
    void aBadLineBeforeReopenedWasCutByACrash() {
        LogDamage d = new LogDamage("f");
        assertThat(d.unreadable(3, 5, true, "incomplete")).isTrue();
        d.readable(true);
        d.finish();
        assertThat(d.truncated()).contains("f:3: line cut short by a crash skipped");
        assertThat(d.problems()).isEmpty();
    }

    @Test
    void anyOtherBadLineIsAProblemWithItsNumber() {
        LogDamage d = new LogDamage("f");
        d.unreadable(3, 5, true, "nested element <b>");
        d.readable(false);
        d.unreadable(9, 5, true, "incomplete");
        d.finish();
        assertThat(d.problems()).containsExactly("f:3: unreadable line: nested element <b>", "f:9: unreadable line: incomplete");
        assertThat(d.truncated()).isEmpty();
    }
}
