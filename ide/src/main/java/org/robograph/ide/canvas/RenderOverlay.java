package org.robograph.ide.canvas;

import java.util.HashSet;
import java.util.Set;
import org.robograph.ide.editor.document.ElementKey;

/**
 * What is drawn on top of the net: selection, elements with problems, elements highlighted by the
 * analysis, a played marking (shown instead of the document's initial marks, which it never edits),
 * the selection box and the arc being drawn. Mutable and reused between frames.
 */
public final class RenderOverlay {
    public final Set<ElementKey> selection = new HashSet<>();
    public final Set<ElementKey> problems = new HashSet<>();
    public final Set<ElementKey> highlighted = new HashSet<>();
    /** When true the places in {@link #playedMarking} are drawn marked, the document's marks are not. */
    public boolean playedMarkingActive;
    public final Set<String> playedMarking = new HashSet<>();
    /** The transition that produced the played marking; empty for none. */
    public String firedTransition = "";
    public boolean showGrid = true;
    public boolean boxActive;
    public double boxX1;
    public double boxY1;
    public double boxX2;
    public double boxY2;
    public boolean rubberBandActive;
    public String rubberBandFrom;
    public double rubberBandX;
    public double rubberBandY;
}
