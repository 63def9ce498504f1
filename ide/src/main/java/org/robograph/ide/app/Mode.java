package org.robograph.ide.app;

/** The IDE's modes; switchable at any time. */
public enum Mode {
    EDITOR("Editor", true, ""),
    MONITOR("Monitor", true, ""),
    PLAY_LOGGER("Play-logger", true, "");

    private final String label;
    private final boolean available;
    private final String notAvailable;

    Mode(String label, boolean available, String notAvailable) {
        this.label = label;
        this.available = available;
        this.notAvailable = notAvailable;
    }

    public String label() {
        return label;
    }

    public boolean available() {
        return available;
    }

    /** Why the mode shows a placeholder; empty for available modes. */
    public String notAvailableText() {
        return notAvailable;
    }
}
