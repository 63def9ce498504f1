/** Drawing and geometry of a net: viewport, hit-testing, layout, and the renderer with its Canvas, SVG and PNG outputs. */
package org.robograph.ide.canvas;
