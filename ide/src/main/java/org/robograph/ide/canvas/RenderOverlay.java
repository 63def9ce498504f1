package org.robograph.ide.canvas;

import java.util.HashSet;
import java.util.Set;
import org.robograph.ide.editor.document.ElementKey;

/**
 * What is drawn on top of the net: selection, elements with problems, the selection box and the
 * arc being drawn. Mutable and reused between frames.
 */
public final class RenderOverlay {
    public final Set<ElementKey> selection = new HashSet<>();
    public final Set<ElementKey> problems = new HashSet<>();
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
