package org.robograph.sim.world;

/** A world file is malformed or inconsistent; the message names the source, the line and the element. */
public class WorldFormatException extends Exception {
    private final String source;
    private final int line;

    public WorldFormatException(String source, int line, String message) {
        super(source + (line > 0 ? ":" + line : "") + ": " + message);
        this.source = source;
        this.line = line;
    }

    public WorldFormatException(String source, int line, String message, Throwable cause) {
        this(source, line, message);
        initCause(cause);
    }

    public String source() {
        return source;
    }

    /** 1-based line, or 0 when unknown. */
    public int line() {
        return line;
    }
}
