package org.robograph.ide.editor;

import org.robograph.nets.model.ArcKind;

/** The palette: what a press on the canvas does. */
public enum Tool {
    SELECT("Select"), PLACE("Place"), TRANSITION("Transition"), ARC("Arc"), READ_ARC("Read arc"),
    INHIBITOR_ARC("Inhibitor arc");

    private final String label;

    Tool(String label) {
        this.label = label;
    }

    public String label() {
        return label;
    }

    public boolean drawsArcs() {
        return this == ARC || this == READ_ARC || this == INHIBITOR_ARC;
    }

    public ArcKind arcKind() {
        return switch (this) {
            case READ_ARC -> ArcKind.READ;
            case INHIBITOR_ARC -> ArcKind.INHIBITOR;
            default -> ArcKind.NORMAL;
        };
    }
}
