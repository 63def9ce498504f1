package org.robograph.ide.editor.document;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Transition;

/**
 * The net being edited: mutable, element order is declaration order (as written to the file).
 * Changed only through {@link EditCommand}s (run by an {@link UndoStack}), except for the live
 * preview of a drag, which the command then records. Not thread-safe: the FX thread owns it.
 * Nodes read without a position get {@code NaN} coordinates until a layout places them.
 */
public final class NetDocument {
    private NetHeader header;
    private final List<PlaceNode> places = new ArrayList<>();
    private final List<TransitionNode> transitions = new ArrayList<>();
    private final List<ArcEdge> arcs = new ArrayList<>();
    private final Map<String, NetNode> nodesById = new HashMap<>();
    private final Map<ElementKey, ArcEdge> arcsByKey = new HashMap<>();
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
    private long version;

    public NetDocument(String name) {
        this.header = NetHeader.named(name);
    }

    public static NetDocument fromNet(PetriNet net) {
        NetDocument doc = new NetDocument(net.name());
        doc.header = new NetHeader(net.name(), net.description(), net.parameters(), net.variables());
        for (Place p : net.places()) {
            Position pos = p.position().orElse(new Position(Double.NaN, Double.NaN));
            doc.insertNode(doc.places.size(), new PlaceNode(p.id(), p.name(), pos.x(), pos.y(), p.marked(),
                    p.isFinal(), p.actions()));
        }
        for (Transition t : net.transitions()) {
            Position pos = t.position().orElse(new Position(Double.NaN, Double.NaN));
            doc.insertNode(doc.transitions.size(), new TransitionNode(t.id(), t.name(), pos.x(), pos.y(),
                    t.priority(), t.trigger(), t.guard(), t.actions()));
        }
        for (Arc a : net.arcs()) {
            doc.insertArc(doc.arcs.size(), new ArcEdge(a.id(), a.from(), a.to(), a.kind(), a.points()));
        }
        doc.version = 0;
        return doc;
    }

    /** The immutable net this document describes now (positions rounded to whole canvas units). */
    public PetriNet toNet() {
        List<Place> ps = new ArrayList<>(places.size());
        for (PlaceNode p : places) {
            ps.add(new Place(p.id(), p.name(), p.marked(), p.isFinal(), position(p), p.actions()));
        }
        List<Transition> ts = new ArrayList<>(transitions.size());
        for (TransitionNode t : transitions) {
            ts.add(new Transition(t.id(), t.name(), position(t), t.priority(), t.trigger(), t.guard(),
                    t.actions()));
        }
        List<Arc> as = new ArrayList<>(arcs.size());
        for (ArcEdge a : arcs) {
            as.add(new Arc(a.id(), a.from(), a.to(), a.kind(), a.points().stream()
                    .map(q -> new Position(Math.round(q.x()), Math.round(q.y()))).toList()));
        }
        return new PetriNet(header.name(), header.description(), header.parameters(), header.variables(),
                ps, ts, as);
    }

    private static Optional<Position> position(NetNode n) {
        if (Double.isNaN(n.x()) || Double.isNaN(n.y())) {
            return Optional.empty();
        }
        return Optional.of(new Position(Math.round(n.x()), Math.round(n.y())));
    }

    public NetHeader header() {
        return header;
    }

    public List<PlaceNode> places() {
        return Collections.unmodifiableList(places);
    }

    public List<TransitionNode> transitions() {
        return Collections.unmodifiableList(transitions);
    }

    public List<ArcEdge> arcs() {
        return Collections.unmodifiableList(arcs);
    }

    public Optional<NetNode> node(String id) {
        return Optional.ofNullable(nodesById.get(id));
    }

    /** The node or {@code null}; for drawing loops that must not allocate. */
    public NetNode nodeOrNull(String id) {
        return nodesById.get(id);
    }

    public Optional<ArcEdge> arc(ElementKey key) {
        return Optional.ofNullable(arcsByKey.get(key));
    }

    public Optional<ArcEdge> arc(String from, String to) {
        return arc(ElementKey.arc(from, to));
    }

    public boolean contains(ElementKey key) {
        return switch (key.kind()) {
            case PLACE -> nodesById.get(key.id()) instanceof PlaceNode;
            case TRANSITION -> nodesById.get(key.id()) instanceof TransitionNode;
            case ARC -> arcsByKey.containsKey(key);
        };
    }

    public int size() {
        return places.size() + transitions.size();
    }

    public boolean hasUnpositionedNodes() {
        return nodesById.values().stream().anyMatch(n -> Double.isNaN(n.x()) || Double.isNaN(n.y()));
    }

    /** Grows on every change; views redraw when it moved. */
    public long version() {
        return version;
    }

    /** A fresh id {@code prefix<n>} that no node uses yet. */
    public String freshId(String prefix) {
        int n = 1;
        while (nodesById.containsKey(prefix + n)) {
            n++;
        }
        return prefix + n;
    }

    public void addListener(Runnable listener) {
        listeners.add(listener);
    }

    public void removeListener(Runnable listener) {
        listeners.remove(listener);
    }

    void fireChanged() {
        version++;
        for (Runnable l : listeners) {
            l.run();
        }
    }

    // ---- primitives used by the commands (and the live drag preview) ----

    int indexOfNode(String id) {
        NetNode n = nodesById.get(id);
        if (n instanceof PlaceNode) {
            return indexOf(places, id);
        }
        if (n instanceof TransitionNode) {
            return indexOf(transitions, id);
        }
        return -1;
    }

    private static int indexOf(List<? extends NetNode> list, String id) {
        for (int i = 0; i < list.size(); i++) {
            if (list.get(i).id().equals(id)) {
                return i;
            }
        }
        return -1;
    }

    int indexOfArc(ElementKey key) {
        for (int i = 0; i < arcs.size(); i++) {
            if (arcs.get(i).key().equals(key)) {
                return i;
            }
        }
        return -1;
    }

    void insertNode(int index, NetNode node) {
        if (nodesById.containsKey(node.id())) {
            throw new IllegalArgumentException("id '" + node.id() + "' is already used");
        }
        if (node instanceof PlaceNode p) {
            places.add(Math.min(index, places.size()), p);
        } else if (node instanceof TransitionNode t) {
            transitions.add(Math.min(index, transitions.size()), t);
        }
        nodesById.put(node.id(), node);
    }

    NetNode removeNode(String id) {
        NetNode n = nodesById.remove(id);
        if (n instanceof PlaceNode) {
            places.removeIf(p -> p.id().equals(id));
        } else if (n instanceof TransitionNode) {
            transitions.removeIf(t -> t.id().equals(id));
        }
        return n;
    }

    /** Replaces the node with the same id as {@code node}, keeping its place in the order. */
    void replaceNode(NetNode node) {
        replaceNode(node.id(), node);
    }

    void replaceNode(String oldId, NetNode node) {
        NetNode old = nodesById.get(oldId);
        if (old == null || old.getClass() != node.getClass()) {
            throw new IllegalArgumentException("no " + node.key().kind() + " '" + oldId + "'");
        }
        if (!oldId.equals(node.id()) && nodesById.containsKey(node.id())) {
            throw new IllegalArgumentException("id '" + node.id() + "' is already used");
        }
        if (node instanceof PlaceNode p) {
            places.set(indexOf(places, oldId), p);
        } else {
            transitions.set(indexOf(transitions, oldId), (TransitionNode) node);
        }
        nodesById.remove(oldId);
        nodesById.put(node.id(), node);
    }

    /** Moves a node without recording an edit: the live preview of a drag. */
    public void previewMove(String id, double x, double y) {
        NetNode n = nodesById.get(id);
        if (n != null) {
            replaceNode(n.at(x, y));
            version++;
        }
    }

    void insertArc(int index, ArcEdge arc) {
        if (arcsByKey.containsKey(arc.key())) {
            throw new IllegalArgumentException("arc " + arc.from() + "->" + arc.to() + " exists already");
        }
        arcs.add(Math.min(index, arcs.size()), arc);
        arcsByKey.put(arc.key(), arc);
    }

    ArcEdge removeArc(ElementKey key) {
        int i = indexOfArc(key);
        if (i < 0) {
            return null;
        }
        arcs.remove(i);
        return arcsByKey.remove(key);
    }

    void replaceArc(ElementKey key, ArcEdge arc) {
        int i = indexOfArc(key);
        if (i < 0) {
            throw new IllegalArgumentException("no arc " + key.id());
        }
        arcsByKey.remove(key);
        arcs.set(i, arc);
        arcsByKey.put(arc.key(), arc);
    }

    void setHeader(NetHeader h) {
        this.header = h;
    }
}
