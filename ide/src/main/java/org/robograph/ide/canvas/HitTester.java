package org.robograph.ide.canvas;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.OptionalInt;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.nets.model.Position;

/**
 * Which element is at a world point, and which lie in a box: pure geometry over the document,
 * testable without a toolkit. Nodes win over arcs; later-declared nodes (drawn on top) win.
 */
public final class HitTester {
    private final double[] a = new double[2];
    private final double[] b = new double[2];

    /** The topmost element within {@code tolerance} world units of (wx, wy). */
    public Optional<ElementKey> hit(NetDocument doc, double wx, double wy, double tolerance) {
        Optional<NetNode> n = nodeAt(doc, wx, wy, tolerance);
        if (n.isPresent()) {
            return Optional.of(n.get().key());
        }
        ArcEdge best = null;
        double bestDistance = tolerance;
        for (ArcEdge arc : doc.arcs()) {
            double d = distanceToArc(doc, arc, wx, wy);
            if (d <= bestDistance) {
                bestDistance = d;
                best = arc;
            }
        }
        return Optional.ofNullable(best).map(ArcEdge::key);
    }

    public Optional<NetNode> nodeAt(NetDocument doc, double wx, double wy, double tolerance) {
        NetNode found = null;
        for (NetNode p : doc.places()) {
            if (Shapes.contains(p, wx, wy, tolerance)) {
                found = p;
            }
        }
        for (NetNode t : doc.transitions()) {
            if (Shapes.contains(t, wx, wy, tolerance)) {
                found = t;
            }
        }
        return Optional.ofNullable(found);
    }

    /** The index of the bend point of {@code arc} near (wx, wy). */
    public OptionalInt bendPointAt(ArcEdge arc, double wx, double wy, double tolerance) {
        List<Position> pts = arc.points();
        for (int i = 0; i < pts.size(); i++) {
            if (Math.hypot(pts.get(i).x() - wx, pts.get(i).y() - wy) <= Shapes.BEND_RADIUS + tolerance) {
                return OptionalInt.of(i);
            }
        }
        return OptionalInt.empty();
    }

    /** Index of the arc segment nearest (wx, wy): a new bend point inserted there keeps the route. */
    public int segmentAt(NetDocument doc, ArcEdge arc, double wx, double wy) {
        NetNode from = doc.nodeOrNull(arc.from());
        NetNode to = doc.nodeOrNull(arc.to());
        List<Position> pts = arc.points();
        double px = from.x();
        double py = from.y();
        int best = 0;
        double bestD = Double.MAX_VALUE;
        for (int i = 0; i <= pts.size(); i++) {
            double qx = i < pts.size() ? pts.get(i).x() : to.x();
            double qy = i < pts.size() ? pts.get(i).y() : to.y();
            double d = Shapes.distanceToSegment(wx, wy, px, py, qx, qy);
            if (d < bestD) {
                bestD = d;
                best = i;
            }
            px = qx;
            py = qy;
        }
        return best;
    }

    public double distanceToArc(NetDocument doc, ArcEdge arc, double wx, double wy) {
        NetNode from = doc.nodeOrNull(arc.from());
        NetNode to = doc.nodeOrNull(arc.to());
        if (from == null || to == null) {
            return Double.MAX_VALUE;
        }
        List<Position> pts = arc.points();
        double px = from.x();
        double py = from.y();
        double best = Double.MAX_VALUE;
        for (int i = 0; i <= pts.size(); i++) {
            double qx = i < pts.size() ? pts.get(i).x() : to.x();
            double qy = i < pts.size() ? pts.get(i).y() : to.y();
            if (i == 0) {
                Shapes.boundaryToward(from, qx, qy, a);
                px = a[0];
                py = a[1];
            }
            if (i == pts.size()) {
                Shapes.boundaryToward(to, px, py, b);
                qx = b[0];
                qy = b[1];
            }
            best = Math.min(best, Shapes.distanceToSegment(wx, wy, px, py, qx, qy));
            px = qx;
            py = qy;
        }
        return best;
    }

    /** Nodes whose centre lies in the box, and arcs whose ends both do. */
    public List<ElementKey> inBox(NetDocument doc, double x1, double y1, double x2, double y2) {
        double minX = Math.min(x1, x2);
        double maxX = Math.max(x1, x2);
        double minY = Math.min(y1, y2);
        double maxY = Math.max(y1, y2);
        List<ElementKey> keys = new ArrayList<>();
        for (NetNode n : doc.places()) {
            if (n.x() >= minX && n.x() <= maxX && n.y() >= minY && n.y() <= maxY) {
                keys.add(n.key());
            }
        }
        for (NetNode n : doc.transitions()) {
            if (n.x() >= minX && n.x() <= maxX && n.y() >= minY && n.y() <= maxY) {
                keys.add(n.key());
            }
        }
        for (ArcEdge arc : doc.arcs()) {
            NetNode f = doc.nodeOrNull(arc.from());
            NetNode t = doc.nodeOrNull(arc.to());
            if (f != null && t != null && inside(f, minX, minY, maxX, maxY) && inside(t, minX, minY, maxX, maxY)) {
                keys.add(arc.key());
            }
        }
        return keys;
    }

    private static boolean inside(NetNode n, double minX, double minY, double maxX, double maxY) {
        return n.x() >= minX && n.x() <= maxX && n.y() >= minY && n.y() <= maxY;
    }
}
