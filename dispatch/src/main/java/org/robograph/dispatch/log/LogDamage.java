package org.robograph.dispatch.log;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * What a reader of one {@code *.log.xml} found wrong, by the rules every reader shares: a last line
 * without its newline that is not one element was cut by a crash while writing (skipped, reported as
 * truncated, reading stops); a bad line followed by {@code reopened} was cut short by a crash before a
 * restart (truncated too); any other bad line is a problem with its line number. {@link LogReader} and
 * the IDE's byte index both follow it.
 */
public final class LogDamage {
    private final String name;
    private final List<String> problems = new ArrayList<>();
    private Optional<String> truncated = Optional.empty();
    private String pendingBad;
    private int pendingBadLine;

    /** {@code name}: the file, as messages name it. */
    public LogDamage(String name) {
        this.name = name;
    }

    /**
     * A line that is not one element ({@code why} says how); false when it was the cut last line and
     * reading must stop.
     */
    public boolean unreadable(int lineNo, int length, boolean newline, String why) {
        if (!newline) {
            truncated = Optional.of(name + ":" + lineNo + ": truncated last line (" + length + " characters) skipped");
            return false;
        }
        settlePending();
        pendingBad = why;
        pendingBadLine = lineNo;
        return true;
    }

    /** A readable line: a bad line just before a {@code reopened} marker was cut short by a crash. */
    public void readable(boolean reopened) {
        if (pendingBad != null && reopened) {
            truncated = Optional.of(name + ":" + pendingBadLine + ": line cut short by a crash skipped");
            pendingBad = null;
        }
        settlePending();
    }

    /** Any other problem with a line (e.g. a header that is not a log's). */
    public void problem(int lineNo, String what) {
        problems.add(name + ":" + lineNo + ": " + what);
    }

    /** The end of the file: a bad line still pending is a problem. */
    public void finish() {
        settlePending();
    }

    private void settlePending() {
        if (pendingBad != null) {
            problems.add(name + ":" + pendingBadLine + ": unreadable line: " + pendingBad);
            pendingBad = null;
        }
    }

    public List<String> problems() {
        return List.copyOf(problems);
    }

    public Optional<String> truncated() {
        return truncated;
    }
}
