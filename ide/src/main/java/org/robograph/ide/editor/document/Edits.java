package org.robograph.ide.editor.document;

import java.util.ArrayList;
import java.util.Collection;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.robograph.nets.model.Position;

/** The editor's commands. Each factory returns one undoable {@link EditCommand}. */
public final class Edits {
    private Edits() {
    }

    /** Adds nodes then arcs, appended in the order given (create and paste). */
    public static EditCommand add(String description, List<? extends NetNode> nodes, List<ArcEdge> arcs) {
        List<NetNode> ns = List.copyOf(nodes);
        List<ArcEdge> as = List.copyOf(arcs);
        return new EditCommand() {
            @Override
            public void apply(NetDocument doc) {
                for (NetNode n : ns) {
                    doc.insertNode(Integer.MAX_VALUE, n);
                }
                for (ArcEdge a : as) {
                    doc.insertArc(Integer.MAX_VALUE, a);
                }
            }

            @Override
            public void revert(NetDocument doc) {
                for (ArcEdge a : as) {
                    doc.removeArc(a.key());
                }
                for (NetNode n : ns) {
                    doc.removeNode(n.id());
                }
            }

            @Override
            public String description() {
                return description;
            }
        };
    }

    public static EditCommand addNode(NetNode node) {
        return add("add " + node.key().kind().name().toLowerCase() + " '" + node.id() + "'", List.of(node), List.of());
    }

    public static EditCommand addArc(ArcEdge arc) {
        return add("add arc " + arc.from() + "->" + arc.to(), List.of(), List.of(arc));
    }

    /** Deletes the elements and every arc touching a deleted node; undo puts each back where it was. */
    public static EditCommand delete(NetDocument doc, Collection<ElementKey> keys) {
        record Indexed<T>(int index, T element) {
        }
        List<Indexed<NetNode>> nodes = new ArrayList<>();
        Set<String> nodeIds = new LinkedHashSet<>();
        for (ElementKey k : keys) {
            if (k.isNode() && doc.contains(k)) {
                nodeIds.add(k.id());
                nodes.add(new Indexed<>(doc.indexOfNode(k.id()), doc.nodeOrNull(k.id())));
            }
        }
        List<Indexed<ArcEdge>> arcs = new ArrayList<>();
        List<ArcEdge> all = doc.arcs();
        for (int i = 0; i < all.size(); i++) {
            ArcEdge a = all.get(i);
            if (keys.contains(a.key()) || nodeIds.contains(a.from()) || nodeIds.contains(a.to())) {
                arcs.add(new Indexed<>(i, a));
            }
        }
        nodes.sort(Comparator.comparingInt(Indexed::index));
        int count = nodes.size() + arcs.size();
        return new EditCommand() {
            @Override
            public void apply(NetDocument d) {
                for (Indexed<ArcEdge> a : arcs) {
                    d.removeArc(a.element().key());
                }
                for (Indexed<NetNode> n : nodes) {
                    d.removeNode(n.element().id());
                }
            }

            @Override
            public void revert(NetDocument d) {
                for (Indexed<NetNode> n : nodes) {
                    d.insertNode(n.index(), n.element());
                }
                for (Indexed<ArcEdge> a : arcs) {
                    d.insertArc(a.index(), a.element());
                }
            }

            @Override
            public String description() {
                return "delete " + count + (count == 1 ? " element" : " elements");
            }
        };
    }

    /**
     * Sets node positions and arc bend points, from {@code before} to {@code after} (move, nudge,
     * auto-layout). Maps hold only what changes.
     */
    public static EditCommand reposition(String description, Map<String, Position> before,
                                         Map<String, Position> after, Map<ElementKey, List<Position>> pointsBefore,
                                         Map<ElementKey, List<Position>> pointsAfter) {
        Map<String, Position> b = new LinkedHashMap<>(before);
        Map<String, Position> a = new LinkedHashMap<>(after);
        Map<ElementKey, List<Position>> pb = new HashMap<>(pointsBefore);
        Map<ElementKey, List<Position>> pa = new HashMap<>(pointsAfter);
        return new EditCommand() {
            @Override
            public void apply(NetDocument doc) {
                set(doc, a, pa);
            }

            @Override
            public void revert(NetDocument doc) {
                set(doc, b, pb);
            }

            private void set(NetDocument doc, Map<String, Position> pos, Map<ElementKey, List<Position>> pts) {
                pos.forEach((id, p) -> doc.replaceNode(doc.nodeOrNull(id).at(p.x(), p.y())));
                pts.forEach((k, p) -> doc.replaceArc(k, doc.arc(k).orElseThrow().withPoints(p)));
            }

            @Override
            public String description() {
                return description;
            }
        };
    }

    /**
     * Moves nodes by (dx, dy) and, with them, the bend points of arcs whose both ends move.
     * {@code origin} holds the positions before the move (the document may already show a preview).
     */
    public static EditCommand move(NetDocument doc, Map<String, Position> origin, double dx, double dy) {
        Map<String, Position> after = new LinkedHashMap<>();
        origin.forEach((id, p) -> after.put(id, new Position(p.x() + dx, p.y() + dy)));
        Map<ElementKey, List<Position>> pb = new HashMap<>();
        Map<ElementKey, List<Position>> pa = new HashMap<>();
        for (ArcEdge arc : doc.arcs()) {
            if (!arc.points().isEmpty() && origin.containsKey(arc.from()) && origin.containsKey(arc.to())) {
                pb.put(arc.key(), arc.points());
                pa.put(arc.key(), arc.points().stream().map(q -> new Position(q.x() + dx, q.y() + dy)).toList());
            }
        }
        int n = origin.size();
        return reposition("move " + n + (n == 1 ? " element" : " elements"), origin, after, pb, pa);
    }

    /** Replaces a node by a changed version with the same id (rename, marks, trigger, actions...). */
    public static EditCommand replace(String description, NetNode before, NetNode after) {
        if (!before.id().equals(after.id())) {
            throw new IllegalArgumentException("use changeId to change an id");
        }
        return new EditCommand() {
            @Override
            public void apply(NetDocument doc) {
                doc.replaceNode(after);
            }

            @Override
            public void revert(NetDocument doc) {
                doc.replaceNode(before);
            }

            @Override
            public String description() {
                return description;
            }
        };
    }

    /** Replaces an arc by a changed version between the same nodes (kind, bend points). */
    public static EditCommand replace(String description, ArcEdge before, ArcEdge after) {
        if (!before.key().equals(after.key())) {
            throw new IllegalArgumentException("an arc keeps its ends");
        }
        return new EditCommand() {
            @Override
            public void apply(NetDocument doc) {
                doc.replaceArc(before.key(), after);
            }

            @Override
            public void revert(NetDocument doc) {
                doc.replaceArc(after.key(), before);
            }

            @Override
            public String description() {
                return description;
            }
        };
    }

    /** Gives a node a new id and points its arcs at it. */
    public static EditCommand changeId(String oldId, String newId) {
        return new EditCommand() {
            @Override
            public void apply(NetDocument doc) {
                rename(doc, oldId, newId);
            }

            @Override
            public void revert(NetDocument doc) {
                rename(doc, newId, oldId);
            }

            private void rename(NetDocument doc, String from, String to) {
                NetNode n = doc.nodeOrNull(from);
                doc.replaceNode(from, n.withId(to));
                for (ArcEdge a : List.copyOf(doc.arcs())) {
                    if (a.touches(from)) {
                        doc.replaceArc(a.key(), a.withEnds(a.from().equals(from) ? to : a.from(),
                                a.to().equals(from) ? to : a.to()));
                    }
                }
            }

            @Override
            public String description() {
                return "change id '" + oldId + "' to '" + newId + "'";
            }
        };
    }

    public static EditCommand header(String description, NetHeader before, NetHeader after) {
        return new EditCommand() {
            @Override
            public void apply(NetDocument doc) {
                doc.setHeader(after);
            }

            @Override
            public void revert(NetDocument doc) {
                doc.setHeader(before);
            }

            @Override
            public String description() {
                return description;
            }
        };
    }
}
