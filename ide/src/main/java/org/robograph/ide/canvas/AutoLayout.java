package org.robograph.ide.canvas;

import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.Deque;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.nets.model.Position;

/**
 * A layered ("Sugiyama-lite") layout for nets read without positions: layer = BFS depth from the
 * initially marked places (then from any node not reached yet), one top-down barycentre sweep to
 * order each layer, and one grid cell per node, so no two nodes overlap.
 */
public final class AutoLayout {
    public static final double LAYER_GAP = 70;
    public static final double COLUMN_GAP = 90;
    public static final double ORIGIN = 60;

    private AutoLayout() {
    }

    /** A position for every node of the document, by id. */
    public static Map<String, Position> layout(NetDocument doc) {
        List<NetNode> nodes = new ArrayList<>();
        nodes.addAll(doc.places());
        nodes.addAll(doc.transitions());
        Map<String, Integer> order = new HashMap<>();
        for (int i = 0; i < nodes.size(); i++) {
            order.put(nodes.get(i).id(), i);
        }
        Map<String, List<String>> succ = new HashMap<>();
        Map<String, List<String>> pred = new HashMap<>();
        for (ArcEdge a : doc.arcs()) {
            if (order.containsKey(a.from()) && order.containsKey(a.to())) {
                succ.computeIfAbsent(a.from(), k -> new ArrayList<>()).add(a.to());
                pred.computeIfAbsent(a.to(), k -> new ArrayList<>()).add(a.from());
            }
        }
        Map<String, Integer> depth = new HashMap<>();
        Deque<String> queue = new ArrayDeque<>();
        for (NetNode n : nodes) {
            if (n instanceof PlaceNode p && p.marked()) {
                depth.put(n.id(), 0);
                queue.add(n.id());
            }
        }
        bfs(queue, depth, succ);
        for (NetNode n : nodes) {
            if (!depth.containsKey(n.id()) && pred.getOrDefault(n.id(), List.of()).isEmpty()) {
                depth.put(n.id(), 0);
                queue.add(n.id());
            }
        }
        bfs(queue, depth, succ);
        for (NetNode n : nodes) {
            if (!depth.containsKey(n.id())) {
                depth.put(n.id(), 0);
                queue.add(n.id());
                bfs(queue, depth, succ);
            }
        }
        Map<Integer, List<String>> layers = new java.util.TreeMap<>();
        for (NetNode n : nodes) {
            layers.computeIfAbsent(depth.get(n.id()), k -> new ArrayList<>()).add(n.id());
        }
        Map<String, Double> column = new HashMap<>();
        int widest = layers.values().stream().mapToInt(List::size).max().orElse(1);
        Map<String, Position> result = new LinkedHashMap<>();
        for (Map.Entry<Integer, List<String>> layer : layers.entrySet()) {
            List<String> ids = layer.getValue();
            Map<String, Double> bary = new HashMap<>();
            for (String id : ids) {
                List<String> ps = pred.getOrDefault(id, List.of());
                bary.put(id, ps.stream().filter(column::containsKey).mapToDouble(column::get).average()
                        .orElse(order.get(id)));
            }
            ids.sort(Comparator.comparingDouble((String id) -> bary.get(id)).thenComparingInt(order::get));
            double offset = (widest - ids.size()) / 2.0;
            for (int i = 0; i < ids.size(); i++) {
                double col = Math.floor(offset) + i;
                column.put(ids.get(i), col);
                result.put(ids.get(i), new Position(ORIGIN + col * COLUMN_GAP, ORIGIN + layer.getKey() * LAYER_GAP));
            }
        }
        Map<String, Position> inDocOrder = new LinkedHashMap<>();
        for (NetNode n : nodes) {
            inDocOrder.put(n.id(), result.get(n.id()));
        }
        return inDocOrder;
    }

    private static void bfs(Deque<String> queue, Map<String, Integer> depth, Map<String, List<String>> succ) {
        while (!queue.isEmpty()) {
            String id = queue.poll();
            int d = depth.get(id);
            for (String next : succ.getOrDefault(id, List.of())) {
                if (!depth.containsKey(next)) {
                    depth.put(next, d + 1);
                    queue.add(next);
                }
            }
        }
    }
}
