package org.robograph.ide.editor;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.OptionalInt;
import java.util.Set;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.LongProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleLongProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableSet;
import org.robograph.ide.canvas.AutoLayout;
import org.robograph.ide.canvas.Grid;
import org.robograph.ide.canvas.HitTester;
import org.robograph.ide.canvas.RenderOverlay;
import org.robograph.ide.canvas.Shapes;
import org.robograph.ide.canvas.Viewport;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.Edits;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.ide.editor.document.TransitionNode;
import org.robograph.ide.editor.document.UndoStack;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Position;

/**
 * The canvas' behaviour, in screen coordinates in and commands out: tools, selection (click, shift,
 * box), drag-move with snapping, arcs by dragging from node to node, bend points, zoom and pan,
 * copy/paste, delete, auto-layout. Knows no control: the view forwards mouse events and redraws
 * when {@link #repaintProperty()} moves.
 */
public final class NetCanvasViewModel {
    /** Screen pixels within which a press still hits an element. */
    public static final double HIT_PIXELS = 4;

    private enum Drag { NONE, MOVE, BOX, PAN, ARC, BEND }

    private final ObjectProperty<UndoStack> stack = new SimpleObjectProperty<>();
    private final ObjectProperty<Tool> tool = new SimpleObjectProperty<>(Tool.SELECT);
    private final ObservableSet<ElementKey> selection = FXCollections.observableSet();
    private final BooleanProperty snapToGrid = new SimpleBooleanProperty(true);
    private final LongProperty repaint = new SimpleLongProperty();
    private final StringProperty status = new SimpleStringProperty("");
    private final Viewport viewport = new Viewport();
    private final RenderOverlay overlay = new RenderOverlay();
    private final HitTester hits = new HitTester();
    private final Runnable documentListener = this::documentChanged;

    private Drag drag = Drag.NONE;
    private double pressX;
    private double pressY;
    private double lastX;
    private double lastY;
    private String anchorId;
    private final Map<String, Position> moveOrigin = new LinkedHashMap<>();
    private ElementKey bendArc;
    private int bendIndex;
    private List<NetNode> clipboardNodes = List.of();
    private List<ArcEdge> clipboardArcs = List.of();
    private int pasteCount;

    public NetCanvasViewModel() {
        selection.addListener((javafx.collections.SetChangeListener<ElementKey>) c -> {
            overlay.selection.clear();
            overlay.selection.addAll(selection);
            requestRepaint();
        });
        stack.addListener((o, old, s) -> {
            selection.clear();
            if (old != null) {
                old.document().removeListener(documentListener);
            }
            if (s != null) {
                s.document().addListener(documentListener);
            }
            requestRepaint();
        });
    }

    private void documentChanged() {
        NetDocument doc = document();
        if (doc != null) {
            selection.removeIf(k -> !doc.contains(k));
        }
        requestRepaint();
    }

    public ObjectProperty<UndoStack> stackProperty() {
        return stack;
    }

    public NetDocument document() {
        return stack.get() == null ? null : stack.get().document();
    }

    public ObjectProperty<Tool> toolProperty() {
        return tool;
    }

    public ObservableSet<ElementKey> selection() {
        return selection;
    }

    public BooleanProperty snapToGridProperty() {
        return snapToGrid;
    }

    public LongProperty repaintProperty() {
        return repaint;
    }

    public StringProperty statusProperty() {
        return status;
    }

    public Viewport viewport() {
        return viewport;
    }

    public RenderOverlay overlay() {
        return overlay;
    }

    public void requestRepaint() {
        repaint.set(repaint.get() + 1);
    }

    /** Marks elements that have problems (drawn with a red outline). */
    public void setProblemElements(Set<ElementKey> keys) {
        overlay.problems.clear();
        overlay.problems.addAll(keys);
        requestRepaint();
    }

    /** Elements the analysis points at (drawn with an amber outline); empty to clear. */
    public void setHighlighted(Set<ElementKey> keys) {
        overlay.highlighted.clear();
        overlay.highlighted.addAll(keys);
        requestRepaint();
    }

    public Set<ElementKey> highlighted() {
        return Set.copyOf(overlay.highlighted);
    }

    /**
     * Shows {@code marked} (place ids) instead of the document's initial marks, with the transition
     * {@code fired} that led to it outlined; the document is not changed.
     */
    public void showPlayedMarking(Set<String> marked, Optional<String> fired) {
        overlay.playedMarkingActive = true;
        overlay.playedMarking.clear();
        overlay.playedMarking.addAll(marked);
        overlay.firedTransition = fired.orElse("");
        requestRepaint();
    }

    /** Back to drawing the document's own marks. */
    public void clearPlayedMarking() {
        overlay.playedMarkingActive = false;
        overlay.playedMarking.clear();
        overlay.firedTransition = "";
        requestRepaint();
    }

    /** The marking shown instead of the document's marks, if one is. */
    public Optional<Set<String>> playedMarking() {
        return overlay.playedMarkingActive ? Optional.of(Set.copyOf(overlay.playedMarking)) : Optional.empty();
    }

    private double tolerance() {
        return HIT_PIXELS / viewport.scale();
    }

    private double snap(double v) {
        return snapToGrid.get() ? Grid.snap(v) : v;
    }

    // ---------------- mouse ----------------

    /**
     * A press at screen (sx, sy). {@code secondary} is the right or middle button (pans);
     * {@code shift} adds to or toggles in the selection; {@code clicks} is 2 for a double click.
     */
    public void press(double sx, double sy, boolean secondary, boolean shift, int clicks) {
        NetDocument doc = document();
        if (doc == null) {
            return;
        }
        pressX = lastX = sx;
        pressY = lastY = sy;
        drag = Drag.NONE;
        if (secondary) {
            drag = Drag.PAN;
            return;
        }
        double wx = viewport.toWorldX(sx);
        double wy = viewport.toWorldY(sy);
        Optional<ElementKey> hit = hits.hit(doc, wx, wy, tolerance());
        Tool t = tool.get();
        if (t.drawsArcs()) {
            Optional<NetNode> n = hits.nodeAt(doc, wx, wy, tolerance());
            if (n.isPresent()) {
                drag = Drag.ARC;
                overlay.rubberBandActive = true;
                overlay.rubberBandFrom = n.get().id();
                overlay.rubberBandX = sx;
                overlay.rubberBandY = sy;
            }
            return;
        }
        if ((t == Tool.PLACE || t == Tool.TRANSITION) && hit.isEmpty()) {
            createNode(t, snap(wx), snap(wy));
            return;
        }
        if (clicks >= 2 && pressOnArcTwice(doc, wx, wy)) {
            return;
        }
        OptionalInt bend = selectedArcBend(doc, wx, wy);
        if (bend.isPresent()) {
            drag = Drag.BEND;
            bendIndex = bend.getAsInt();
            return;
        }
        if (hit.isPresent()) {
            ElementKey k = hit.get();
            if (shift) {
                if (!selection.remove(k)) {
                    selection.add(k);
                }
            } else if (!selection.contains(k)) {
                selection.clear();
                selection.add(k);
            }
            if (k.isNode() && selection.contains(k)) {
                drag = Drag.MOVE;
                anchorId = k.id();
                moveOrigin.clear();
                for (ElementKey s : selection) {
                    if (s.isNode()) {
                        NetNode n = doc.nodeOrNull(s.id());
                        moveOrigin.put(n.id(), new Position(n.x(), n.y()));
                    }
                }
            }
            return;
        }
        if (!shift) {
            selection.clear();
        }
        drag = Drag.BOX;
        overlay.boxActive = true;
        overlay.boxX1 = overlay.boxX2 = sx;
        overlay.boxY1 = overlay.boxY2 = sy;
    }

    private OptionalInt selectedArcBend(NetDocument doc, double wx, double wy) {
        for (ElementKey k : selection) {
            if (k.kind() == ElementKey.Kind.ARC) {
                Optional<ArcEdge> arc = doc.arc(k);
                if (arc.isPresent()) {
                    OptionalInt i = hits.bendPointAt(arc.get(), wx, wy, tolerance());
                    if (i.isPresent()) {
                        bendArc = k;
                        return i;
                    }
                }
            }
        }
        return OptionalInt.empty();
    }

    /** Double click on an arc: add a bend point there, or remove the bend point under the mouse. */
    private boolean pressOnArcTwice(NetDocument doc, double wx, double wy) {
        if (hits.nodeAt(doc, wx, wy, tolerance()).isPresent()) {
            return false;
        }
        for (ArcEdge arc : doc.arcs()) {
            OptionalInt i = hits.bendPointAt(arc, wx, wy, tolerance());
            if (i.isPresent()) {
                List<Position> pts = new ArrayList<>(arc.points());
                pts.remove(i.getAsInt());
                stack.get().execute(Edits.replace("remove bend point", arc, arc.withPoints(pts)));
                return true;
            }
        }
        Optional<ElementKey> hit = hits.hit(doc, wx, wy, tolerance());
        if (hit.isPresent() && hit.get().kind() == ElementKey.Kind.ARC) {
            ArcEdge arc = doc.arc(hit.get()).orElseThrow();
            int seg = hits.segmentAt(doc, arc, wx, wy);
            List<Position> pts = new ArrayList<>(arc.points());
            pts.add(seg, new Position(snap(wx), snap(wy)));
            stack.get().execute(Edits.replace("add bend point", arc, arc.withPoints(pts)));
            selection.clear();
            selection.add(arc.key());
            return true;
        }
        return false;
    }

    public void drag(double sx, double sy) {
        NetDocument doc = document();
        if (doc == null) {
            return;
        }
        switch (drag) {
            case PAN -> {
                viewport.panBy(sx - lastX, sy - lastY);
                requestRepaint();
            }
            case MOVE -> {
                double[] d = moveDelta(sx, sy);
                moveOrigin.forEach((id, p) -> doc.previewMove(id, p.x() + d[0], p.y() + d[1]));
                requestRepaint();
            }
            case BOX -> {
                overlay.boxX2 = sx;
                overlay.boxY2 = sy;
                requestRepaint();
            }
            case ARC -> {
                overlay.rubberBandX = sx;
                overlay.rubberBandY = sy;
                requestRepaint();
            }
            default -> {
            }
        }
        lastX = sx;
        lastY = sy;
    }

    private double[] moveDelta(double sx, double sy) {
        Position anchor = moveOrigin.get(anchorId);
        double nx = snap(anchor.x() + (sx - pressX) / viewport.scale());
        double ny = snap(anchor.y() + (sy - pressY) / viewport.scale());
        return new double[] {nx - anchor.x(), ny - anchor.y()};
    }

    public void release(double sx, double sy, boolean shift) {
        NetDocument doc = document();
        if (doc == null) {
            return;
        }
        Drag was = drag;
        drag = Drag.NONE;
        switch (was) {
            case MOVE -> {
                double[] d = moveDelta(sx, sy);
                moveOrigin.forEach((id, p) -> doc.previewMove(id, p.x(), p.y()));
                if (d[0] != 0 || d[1] != 0) {
                    stack.get().execute(Edits.move(doc, moveOrigin, d[0], d[1]));
                }
            }
            case BOX -> {
                overlay.boxActive = false;
                List<ElementKey> in = hits.inBox(doc, viewport.toWorldX(overlay.boxX1), viewport.toWorldY(overlay.boxY1),
                        viewport.toWorldX(sx), viewport.toWorldY(sy));
                selection.addAll(in);
            }
            case ARC -> {
                overlay.rubberBandActive = false;
                Optional<NetNode> target = hits.nodeAt(doc, viewport.toWorldX(sx), viewport.toWorldY(sy), tolerance());
                target.ifPresent(t -> connect(overlay.rubberBandFrom, t.id(), tool.get().arcKind()));
            }
            case BEND -> {
                ArcEdge arc = doc.arc(bendArc).orElse(null);
                if (arc != null && (sx != pressX || sy != pressY)) {
                    List<Position> pts = new ArrayList<>(arc.points());
                    pts.set(bendIndex, new Position(snap(viewport.toWorldX(sx)), snap(viewport.toWorldY(sy))));
                    stack.get().execute(Edits.replace("move bend point", arc, arc.withPoints(pts)));
                }
            }
            default -> {
            }
        }
        requestRepaint();
    }

    /** The wheel: zoom about the mouse. */
    public void scroll(double sx, double sy, double deltaY) {
        if (deltaY == 0) {
            return;
        }
        viewport.zoomAt(sx, sy, Math.pow(1.0015, deltaY));
        requestRepaint();
    }

    // ---------------- commands ----------------

    public Optional<NetNode> createNode(Tool t, double wx, double wy) {
        NetDocument doc = document();
        NetNode n = t == Tool.PLACE ? PlaceNode.at(doc.freshId("p"), wx, wy) : TransitionNode.at(doc.freshId("t"), wx, wy);
        stack.get().execute(Edits.addNode(n));
        selection.clear();
        selection.add(n.key());
        return Optional.of(n);
    }

    /** Adds an arc from one node to another, if the format allows it; says why not otherwise. */
    public boolean connect(String from, String to, ArcKind kind) {
        NetDocument doc = document();
        NetNode a = doc.nodeOrNull(from);
        NetNode b = doc.nodeOrNull(to);
        if (a == null || b == null || a == b) {
            return false;
        }
        if (a.getClass() == b.getClass()) {
            status.set("An arc joins a place and a transition.");
            return false;
        }
        if (kind != ArcKind.NORMAL && !(a instanceof PlaceNode)) {
            status.set("A " + kind.xmlName() + " arc goes from a place to a transition.");
            return false;
        }
        if (doc.arc(from, to).isPresent()) {
            status.set("There is an arc " + from + " -> " + to + " already.");
            return false;
        }
        ArcEdge arc = ArcEdge.of(from, to, kind);
        stack.get().execute(Edits.addArc(arc));
        selection.clear();
        selection.add(arc.key());
        status.set("");
        return true;
    }

    public void deleteSelection() {
        if (document() == null || selection.isEmpty()) {
            return;
        }
        stack.get().execute(Edits.delete(document(), List.copyOf(selection)));
        selection.clear();
    }

    public void selectAll() {
        NetDocument doc = document();
        selection.clear();
        doc.places().forEach(p -> selection.add(p.key()));
        doc.transitions().forEach(t -> selection.add(t.key()));
        doc.arcs().forEach(a -> selection.add(a.key()));
    }

    public void select(ElementKey key) {
        selection.clear();
        if (document() != null && document().contains(key)) {
            selection.add(key);
        }
    }

    /** Copies the selected nodes and the arcs between them. */
    public void copy() {
        NetDocument doc = document();
        List<NetNode> nodes = new ArrayList<>();
        for (NetNode n : allNodes(doc)) {
            if (selection.contains(n.key())) {
                nodes.add(n);
            }
        }
        Set<String> ids = new java.util.HashSet<>();
        nodes.forEach(n -> ids.add(n.id()));
        clipboardNodes = List.copyOf(nodes);
        clipboardArcs = doc.arcs().stream().filter(a -> ids.contains(a.from()) && ids.contains(a.to())).toList();
        pasteCount = 0;
        status.set(nodes.isEmpty() ? "Nothing to copy." : "Copied " + nodes.size() + " node(s).");
    }

    public boolean canPaste() {
        return !clipboardNodes.isEmpty();
    }

    /** Pastes the clipboard with fresh ids, offset from the originals; one undoable edit. */
    public void paste() {
        NetDocument doc = document();
        if (clipboardNodes.isEmpty() || doc == null) {
            return;
        }
        pasteCount++;
        double off = 3 * Grid.SIZE * pasteCount;
        Map<String, String> ids = new HashMap<>();
        Set<String> taken = new java.util.HashSet<>();
        List<NetNode> nodes = new ArrayList<>();
        for (NetNode n : clipboardNodes) {
            String base = n.id() + "_";
            int i = 1;
            while (doc.node(base + i).isPresent() || taken.contains(base + i)) {
                i++;
            }
            taken.add(base + i);
            ids.put(n.id(), base + i);
            nodes.add(n.withId(base + i).at(n.x() + off, n.y() + off));
        }
        List<ArcEdge> arcs = clipboardArcs.stream().map(a -> new ArcEdge(java.util.Optional.empty(), ids.get(a.from()),
                ids.get(a.to()), a.kind(), a.points().stream().map(p -> new Position(p.x() + off, p.y() + off)).toList()))
                .toList();
        stack.get().execute(Edits.add("paste " + nodes.size() + " node(s)", nodes, arcs));
        selection.clear();
        nodes.forEach(n -> selection.add(n.key()));
        arcs.forEach(a -> selection.add(a.key()));
    }

    /** Lays out the whole net in layers (one undoable edit) and fits it into the view. */
    public void autoLayout(double width, double height) {
        NetDocument doc = document();
        Map<String, Position> after = AutoLayout.layout(doc);
        Map<String, Position> before = new LinkedHashMap<>();
        for (NetNode n : allNodes(doc)) {
            before.put(n.id(), new Position(n.x(), n.y()));
        }
        Map<ElementKey, List<Position>> pb = new HashMap<>();
        Map<ElementKey, List<Position>> pa = new HashMap<>();
        for (ArcEdge a : doc.arcs()) {
            if (!a.points().isEmpty()) {
                pb.put(a.key(), a.points());
                pa.put(a.key(), List.of());
            }
        }
        stack.get().execute(Edits.reposition("auto-layout", before, after, pb, pa));
        fit(width, height);
    }

    /** Zooms and pans so that the whole net is in view. */
    public void fit(double width, double height) {
        NetDocument doc = document();
        if (doc == null || doc.size() == 0 || width <= 0 || height <= 0) {
            return;
        }
        double minX = Double.MAX_VALUE;
        double minY = Double.MAX_VALUE;
        double maxX = -Double.MAX_VALUE;
        double maxY = -Double.MAX_VALUE;
        for (NetNode n : allNodes(doc)) {
            if (Double.isNaN(n.x())) {
                continue;
            }
            minX = Math.min(minX, n.x() - Shapes.halfWidth(n));
            minY = Math.min(minY, n.y() - Shapes.halfHeight(n));
            maxX = Math.max(maxX, n.x() + Shapes.halfWidth(n) + 120);
            maxY = Math.max(maxY, n.y() + Shapes.halfHeight(n) + 30);
        }
        if (minX <= maxX) {
            viewport.fit(minX, minY, maxX, maxY, width, height);
            requestRepaint();
        }
    }

    /** Pans so that the element is in the middle of a view of the given size. */
    public void centreOn(ElementKey key, double width, double height) {
        NetDocument doc = document();
        Optional<NetNode> n = key.isNode() ? doc.node(key.id())
                : doc.arc(key).flatMap(a -> doc.node(a.from()));
        n.ifPresent(node -> {
            viewport.set(viewport.scale(), width / 2 - node.x() * viewport.scale(),
                    height / 2 - node.y() * viewport.scale());
            requestRepaint();
        });
    }

    private static List<NetNode> allNodes(NetDocument doc) {
        List<NetNode> all = new ArrayList<>(doc.places());
        all.addAll(doc.transitions());
        return all;
    }
}
