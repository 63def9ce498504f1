package org.robograph.jipc.broker;

import org.robograph.jipc.protocol.RawJson;
import org.robograph.jipc.protocol.Schema;
import org.robograph.jipc.protocol.ServerFrame;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.ConcurrentSkipListSet;

/** The message catalog: every type defined or published, its schema and doc, who publishes and subscribes. */
final class Catalog {
    /** Caps what a hostile client can make the broker remember. */
    static final int MAX_TYPES = 10_000;

    /** One type. Definition fields are replaced by a later {@code define}. */
    static final class TypeInfo {
        final String type;
        volatile Optional<RawJson> schemaJson = Optional.empty();
        volatile Optional<Schema> schema = Optional.empty();
        volatile boolean latest;
        volatile String doc = "";
        final Set<String> publishers = new ConcurrentSkipListSet<>();

        TypeInfo(String type) {
            this.type = type;
        }
    }

    private final ConcurrentHashMap<String, TypeInfo> types = new ConcurrentHashMap<>();

    /** The type's entry, or null when never defined nor published. */
    TypeInfo get(String type) {
        return types.get(type);
    }

    void define(String type, Optional<RawJson> schemaJson, Optional<Schema> schema, boolean latest, String doc,
                String definer) {
        TypeInfo t = entry(type);
        if (t == null) {
            return;
        }
        t.schemaJson = schemaJson;
        t.schema = schema;
        t.latest = latest;
        t.doc = doc;
        t.publishers.add(definer);
    }

    void notePublisher(String type, String name) {
        TypeInfo t = entry(type);
        if (t != null) {
            t.publishers.add(name);
        }
    }

    void forget(String name, Set<String> typesOfClient) {
        for (String type : typesOfClient) {
            TypeInfo t = types.get(type);
            if (t != null) {
                t.publishers.remove(name);
            }
        }
    }

    int size() {
        return types.size();
    }

    List<ServerFrame.CatalogEntry> entries(SubscriptionIndex subs) {
        List<ServerFrame.CatalogEntry> out = new ArrayList<>();
        for (String type : new TreeSet<>(types.keySet())) {
            TypeInfo t = types.get(type);
            Set<String> subscribers = new TreeSet<>();
            for (SubscriptionIndex.Target target : subs.resolve(type)) {
                subscribers.add(target.session().name());
            }
            out.add(new ServerFrame.CatalogEntry(type, t.schemaJson, t.latest, t.doc, List.copyOf(t.publishers),
                    List.copyOf(subscribers)));
        }
        return out;
    }

    private TypeInfo entry(String type) {
        TypeInfo t = types.get(type);
        if (t == null && types.size() < MAX_TYPES) {
            t = types.computeIfAbsent(type, TypeInfo::new);
        }
        return t;
    }
}
