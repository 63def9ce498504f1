package org.robograph.ide.app;

/** The IDE's modes; switchable at any time. */
public enum Mode {
    EDITOR("Editor", true, ""),
    MONITOR("Monitor", false, "The live monitor is not available yet: it arrives with the monitor work "
            + "(connect to a broker, follow every dispatcher's Petri_Net_Status, \"why isn't it firing?\")."),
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
