package org.robograph.jipc.broker;

import org.robograph.jipc.protocol.NamePattern;
import org.robograph.jipc.protocol.TypePattern;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * All subscriptions, indexed for routing. Changes (rare) build a new immutable snapshot; routing (every
 * message) reads the current snapshot and caches, per type, the receivers grouped by client.
 */
final class SubscriptionIndex {
    /** One {@code sub}. */
    record Entry(ClientSession session, String sid, TypePattern type, NamePattern from, boolean self) {
        boolean accepts(ClientSession sender) {
            return (self || session != sender) && (from == null || from.matches(sender.name()));
        }
    }

    /** The subscriptions of one client that match a type. */
    record Target(ClientSession session, Entry[] entries) {
        boolean accepts(ClientSession sender) {
            for (Entry e : entries) {
                if (e.accepts(sender)) {
                    return true;
                }
            }
            return false;
        }
    }

    private static final Target[] NONE = new Target[0];

    private static final class Snapshot {
        final Map<String, List<Entry>> exact;
        final List<Entry> patterns;
        final ConcurrentHashMap<String, Target[]> cache = new ConcurrentHashMap<>();
        final int size;

        Snapshot(Map<String, List<Entry>> exact, List<Entry> patterns, int size) {
            this.exact = exact;
            this.patterns = patterns;
            this.size = size;
        }

        Target[] resolve(String type) {
            Target[] t = cache.get(type);
            if (t != null) {
                return t;
            }
            Map<ClientSession, List<Entry>> by = new LinkedHashMap<>();
            for (Entry e : exact.getOrDefault(type, List.of())) {
                by.computeIfAbsent(e.session(), s -> new ArrayList<>()).add(e);
            }
            for (Entry e : patterns) {
                if (e.type().matches(type)) {
                    by.computeIfAbsent(e.session(), s -> new ArrayList<>()).add(e);
                }
            }
            t = by.isEmpty() ? NONE : by.entrySet().stream()
                    .map(x -> new Target(x.getKey(), x.getValue().toArray(Entry[]::new))).toArray(Target[]::new);
            if (cache.size() > 10_000) {
                cache.clear();
            }
            cache.put(type, t);
            return t;
        }
    }

    private final Map<ClientSession, Map<String, Entry>> bySession = new HashMap<>();
    private volatile Snapshot snapshot = new Snapshot(Map.of(), List.of(), 0);

    Target[] resolve(String type) {
        return snapshot.resolve(type);
    }

    int size() {
        return snapshot.size;
    }

    /** Adds or replaces {@code sid} of a client; returns false when the client has {@code max} already. */
    synchronized boolean add(Entry e, int max) {
        Map<String, Entry> mine = bySession.computeIfAbsent(e.session(), s -> new LinkedHashMap<>());
        if (!mine.containsKey(e.sid()) && mine.size() >= max) {
            return false;
        }
        mine.put(e.sid(), e);
        rebuild();
        return true;
    }

    synchronized boolean remove(ClientSession s, String sid) {
        Map<String, Entry> mine = bySession.get(s);
        if (mine == null || mine.remove(sid) == null) {
            return false;
        }
        rebuild();
        return true;
    }

    synchronized void removeAll(ClientSession s) {
        if (bySession.remove(s) != null) {
            rebuild();
        }
    }

    synchronized int count(ClientSession s) {
        Map<String, Entry> mine = bySession.get(s);
        return mine == null ? 0 : mine.size();
    }

    private void rebuild() {
        Map<String, List<Entry>> exact = new HashMap<>();
        List<Entry> patterns = new ArrayList<>();
        int n = 0;
        for (Map<String, Entry> m : bySession.values()) {
            for (Entry e : m.values()) {
                n++;
                if (e.type().isExact()) {
                    exact.computeIfAbsent(e.type().toString(), k -> new ArrayList<>()).add(e);
                } else {
                    patterns.add(e);
                }
            }
        }
        snapshot = new Snapshot(exact, patterns, n);
    }
}
