package org.robograph.ide.canvas;

import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.ide.editor.document.TransitionNode;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Position;

/**
 * Draws a document through a {@link DrawingSurface}: only what intersects the visible area, without
 * allocating per element per frame (labels are computed once per node version and cached).
 * Below a zoom of {@link #DETAIL_SCALE} the detail lines are left out, below {@link #LABEL_SCALE}
 * the names too.
 */
public final class NetRenderer {
    public static final double DETAIL_SCALE = 0.6;
    public static final double LABEL_SCALE = 0.35;
    private static final double LABEL_SIZE = 12;
    private static final double DETAIL_SIZE = 10;

    private final double[] a = new double[2];
    private final double[] b = new double[2];
    private final double[] xs = new double[4];
    private final double[] ys = new double[4];
    private final Map<String, CachedDetails> detailCache = new HashMap<>();
    private int drawnNodes;
    private int drawnArcs;

    /** Draws the document into a surface of the given size; returns the number of elements drawn. */
    public int draw(NetDocument doc, Viewport vp, double width, double height, RenderOverlay overlay,
                    DrawingSurface g) {
        if (detailCache.size() > 2 * doc.size() + 16) {
            detailCache.clear();
        }
        drawnNodes = 0;
        drawnArcs = 0;
        g.clear(width, height);
        double s = vp.scale();
        double minX = vp.toWorldX(0);
        double minY = vp.toWorldY(0);
        double maxX = vp.toWorldX(width);
        double maxY = vp.toWorldY(height);
        if (overlay.showGrid && s >= 0.5) {
            drawGrid(vp, width, height, g);
        }
        double margin = 40;
        for (ArcEdge arc : doc.arcs()) {
            NetNode from = doc.nodeOrNull(arc.from());
            NetNode to = doc.nodeOrNull(arc.to());
            if (from == null || to == null || !arcVisible(arc, from, to, minX - margin, minY - margin,
                    maxX + margin, maxY + margin)) {
                continue;
            }
            drawArc(arc, from, to, vp, overlay, g);
            drawnArcs++;
        }
        double labelMargin = 260;
        for (PlaceNode p : doc.places()) {
            if (visible(p, minX - margin, minY - margin, maxX + labelMargin, maxY + margin)) {
                drawPlace(p, vp, overlay, g);
                drawLabel(p, vp, g);
                drawnNodes++;
            }
        }
        for (NetNode t : doc.transitions()) {
            if (visible(t, minX - margin, minY - margin, maxX + labelMargin, maxY + margin)) {
                drawTransition(t, vp, overlay, g);
                drawLabel(t, vp, g);
                drawnNodes++;
            }
        }
        if (overlay.rubberBandActive) {
            NetNode from = doc.nodeOrNull(overlay.rubberBandFrom);
            if (from != null) {
                g.stroke(Ink.SELECTION, 1.5, true);
                g.line(vp.toScreenX(from.x()), vp.toScreenY(from.y()), overlay.rubberBandX, overlay.rubberBandY);
            }
        }
        if (overlay.boxActive) {
            double x = Math.min(overlay.boxX1, overlay.boxX2);
            double y = Math.min(overlay.boxY1, overlay.boxY2);
            double w = Math.abs(overlay.boxX2 - overlay.boxX1);
            double h = Math.abs(overlay.boxY2 - overlay.boxY1);
            g.fill(Ink.SELECTION_BOX);
            g.fillRect(x, y, w, h);
            g.stroke(Ink.SELECTION, 1, true);
            g.strokeRect(x, y, w, h);
        }
        return drawnNodes + drawnArcs;
    }

    public int drawnNodes() {
        return drawnNodes;
    }

    public int drawnArcs() {
        return drawnArcs;
    }

    private static boolean visible(NetNode n, double minX, double minY, double maxX, double maxY) {
        return n.x() >= minX && n.x() <= maxX && n.y() >= minY && n.y() <= maxY;
    }

    private static boolean arcVisible(ArcEdge arc, NetNode from, NetNode to, double minX, double minY,
                                      double maxX, double maxY) {
        double lx = Math.min(from.x(), to.x());
        double hx = Math.max(from.x(), to.x());
        double ly = Math.min(from.y(), to.y());
        double hy = Math.max(from.y(), to.y());
        List<Position> pts = arc.points();
        for (int i = 0; i < pts.size(); i++) {
            Position p = pts.get(i);
            lx = Math.min(lx, p.x());
            hx = Math.max(hx, p.x());
            ly = Math.min(ly, p.y());
            hy = Math.max(hy, p.y());
        }
        return hx >= minX && lx <= maxX && hy >= minY && ly <= maxY;
    }

    private static void drawGrid(Viewport vp, double width, double height, DrawingSurface g) {
        double step = Grid.SIZE * 5 * vp.scale();
        g.stroke(Ink.GRID, 1, false);
        double x0 = vp.tx() % step;
        for (double x = x0 < 0 ? x0 + step : x0; x < width; x += step) {
            g.line(x, 0, x, height);
        }
        double y0 = vp.ty() % step;
        for (double y = y0 < 0 ? y0 + step : y0; y < height; y += step) {
            g.line(0, y, width, y);
        }
    }

    private void drawArc(ArcEdge arc, NetNode from, NetNode to, Viewport vp, RenderOverlay overlay,
                         DrawingSurface g) {
        boolean selected = overlay.selection.contains(arc.key());
        boolean problem = overlay.problems.contains(arc.key());
        Ink ink = switch (arc.kind()) {
            case NORMAL -> Ink.ARC;
            case READ -> Ink.READ_ARC;
            case INHIBITOR -> Ink.INHIBITOR_ARC;
        };
        if (problem) {
            ink = Ink.PROBLEM;
        }
        double width = selected ? 2.5 : 1.3;
        g.stroke(selected ? Ink.SELECTION : ink, width, arc.kind() == ArcKind.READ);
        List<Position> pts = arc.points();
        double firstX = pts.isEmpty() ? to.x() : pts.get(0).x();
        double firstY = pts.isEmpty() ? to.y() : pts.get(0).y();
        Shapes.boundaryToward(from, firstX, firstY, a);
        double lastX = pts.isEmpty() ? from.x() : pts.get(pts.size() - 1).x();
        double lastY = pts.isEmpty() ? from.y() : pts.get(pts.size() - 1).y();
        Shapes.boundaryToward(to, lastX, lastY, b);
        double px = vp.toScreenX(a[0]);
        double py = vp.toScreenY(a[1]);
        for (int i = 0; i < pts.size(); i++) {
            double qx = vp.toScreenX(pts.get(i).x());
            double qy = vp.toScreenY(pts.get(i).y());
            g.line(px, py, qx, qy);
            px = qx;
            py = qy;
        }
        double ex = vp.toScreenX(b[0]);
        double ey = vp.toScreenY(b[1]);
        double dx = ex - px;
        double dy = ey - py;
        double len = Math.hypot(dx, dy);
        if (len < 1e-6) {
            return;
        }
        double ux = dx / len;
        double uy = dy / len;
        double s = vp.scale();
        if (arc.kind() == ArcKind.INHIBITOR) {
            double r = Shapes.INHIBITOR_RADIUS * s;
            g.line(px, py, ex - ux * 2 * r, ey - uy * 2 * r);
            g.fill(Ink.BACKGROUND);
            g.fillCircle(ex - ux * r, ey - uy * r, r);
            g.stroke(selected ? Ink.SELECTION : ink, width, false);
            g.strokeCircle(ex - ux * r, ey - uy * r, r);
        } else {
            double al = Shapes.ARROW_LENGTH * s;
            double bx = ex - ux * al;
            double by = ey - uy * al;
            g.line(px, py, bx, by);
            xs[0] = ex;
            ys[0] = ey;
            xs[1] = bx - uy * al * 0.45;
            ys[1] = by + ux * al * 0.45;
            xs[2] = bx + uy * al * 0.45;
            ys[2] = by - ux * al * 0.45;
            if (arc.kind() == ArcKind.READ) {
                g.stroke(selected ? Ink.SELECTION : ink, width, false);
                g.line(xs[1], ys[1], ex, ey);
                g.line(xs[2], ys[2], ex, ey);
            } else {
                g.fill(selected ? Ink.SELECTION : ink);
                g.fillPolygon(xs, ys, 3);
            }
        }
        if (selected) {
            g.fill(Ink.SELECTION);
            for (int i = 0; i < pts.size(); i++) {
                g.fillCircle(vp.toScreenX(pts.get(i).x()), vp.toScreenY(pts.get(i).y()), Shapes.BEND_RADIUS);
            }
        }
    }

    private static void drawPlace(PlaceNode p, Viewport vp, RenderOverlay overlay, DrawingSurface g) {
        double s = vp.scale();
        double cx = vp.toScreenX(p.x());
        double cy = vp.toScreenY(p.y());
        double r = Shapes.PLACE_RADIUS * s;
        g.fill(p.isFinal() ? Ink.FINAL_FILL : Ink.PLACE_FILL);
        g.fillCircle(cx, cy, r);
        boolean selected = overlay.selection.contains(p.key());
        if (overlay.problems.contains(p.key())) {
            g.stroke(Ink.PROBLEM, 2, true);
            g.strokeCircle(cx, cy, r + 4 * s);
        }
        if (overlay.highlighted.contains(p.key())) {
            g.stroke(Ink.HIGHLIGHT, 3, false);
            g.strokeCircle(cx, cy, r + 7 * s);
        }
        g.stroke(selected ? Ink.SELECTION : p.isFinal() ? Ink.FINAL : Ink.OUTLINE, selected ? 3 : 1.8, false);
        g.strokeCircle(cx, cy, r);
        if (p.isFinal()) {
            g.stroke(Ink.FINAL, 1.2, false);
            g.strokeCircle(cx, cy, r - 3 * s);
        }
        if (overlay.playedMarkingActive ? overlay.playedMarking.contains(p.id()) : p.marked()) {
            g.fill(overlay.playedMarkingActive ? Ink.PLAYED_MARK : Ink.MARK);
            g.fillCircle(cx, cy, Shapes.MARK_RADIUS * s);
        }
    }

    private static void drawTransition(NetNode t, Viewport vp, RenderOverlay overlay, DrawingSurface g) {
        double s = vp.scale();
        double x = vp.toScreenX(t.x() - Shapes.TRANSITION_HALF_WIDTH);
        double y = vp.toScreenY(t.y() - Shapes.TRANSITION_HALF_HEIGHT);
        double w = 2 * Shapes.TRANSITION_HALF_WIDTH * s;
        double h = 2 * Shapes.TRANSITION_HALF_HEIGHT * s;
        boolean selected = overlay.selection.contains(t.key());
        if (overlay.problems.contains(t.key())) {
            g.stroke(Ink.PROBLEM, 2, true);
            g.strokeRect(x - 4 * s, y - 4 * s, w + 8 * s, h + 8 * s);
        }
        if (overlay.highlighted.contains(t.key()) || overlay.playedMarkingActive
                && overlay.firedTransition.equals(t.id())) {
            g.stroke(Ink.HIGHLIGHT, 3, false);
            g.strokeRect(x - 7 * s, y - 7 * s, w + 14 * s, h + 14 * s);
        }
        g.fill(selected ? Ink.SELECTION : Ink.TRANSITION);
        g.fillRect(x, y, w, h);
    }

    private void drawLabel(NetNode n, Viewport vp, DrawingSurface g) {
        double s = vp.scale();
        if (s < LABEL_SCALE) {
            return;
        }
        double x = vp.toScreenX(n.x() + Shapes.halfWidth(n) + 6);
        double y = vp.toScreenY(n.y()) - (s >= DETAIL_SCALE ? 2 : -4);
        g.fill(Ink.LABEL);
        g.text(n.name(), x, y, LABEL_SIZE);
        if (s < DETAIL_SCALE) {
            return;
        }
        List<String> details = details(n);
        g.fill(Ink.DETAIL);
        for (int i = 0; i < details.size(); i++) {
            g.text(details.get(i), x, y + (i + 1) * (DETAIL_SIZE + 2), DETAIL_SIZE);
        }
    }

    /** Detail lines change only with the actions, trigger or guard; a move keeps those objects. */
    private List<String> details(NetNode n) {
        CachedDetails c = detailCache.get(n.id());
        Object trigger = n instanceof TransitionNode t ? t.trigger() : null;
        Object guard = n instanceof TransitionNode t ? t.guard() : null;
        if (c == null || c.actions != n.actions() || c.trigger != trigger || c.guard != guard) {
            c = new CachedDetails(n.actions(), trigger, guard, Labels.details(n));
            detailCache.put(n.id(), c);
        }
        return c.lines;
    }

    private record CachedDetails(Object actions, Object trigger, Object guard, List<String> lines) {
    }
}
