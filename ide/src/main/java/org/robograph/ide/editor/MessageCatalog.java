package org.robograph.ide.editor;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import org.robograph.nets.model.ValueType;

/**
 * The message types the palette offers, read from the broker's catalog format
 * {@code {"types":[{"type":..., "schema":{"fields":{"x":"number"}, "required":[...]}, "doc":...}]}}
 * (a file or the built-in one), and updated by {@link #mergeLive} when the live JIPC {@code catalog}
 * answer arrives: the broker's types replace those of the same name, the others stay.
 */
public final class MessageCatalog {
    private volatile Map<String, MessageType> types;
    private volatile String source = "built-in or file catalog";
    private final List<Runnable> listeners = new java.util.concurrent.CopyOnWriteArrayList<>();

    private MessageCatalog(Map<String, MessageType> types) {
        this.types = types;
    }

    /**
     * Takes the broker's types ({@code live}) over the ones known so far, names where they came from and
     * tells the listeners (the editor re-checks the net, the forms list the types again).
     */
    public void mergeLive(MessageCatalog live, String from) {
        Map<String, MessageType> merged = new TreeMap<>(types);
        merged.putAll(live.types);
        types = merged;
        source = from + " (" + live.types.size() + " types live, " + merged.size() + " in all)";
        listeners.forEach(Runnable::run);
    }

    /** Where the types came from, for the status line. */
    public String source() {
        return source;
    }

    /** Called after {@link #mergeLive}. */
    public void onChange(Runnable listener) {
        listeners.add(listener);
    }

    /** The catalog in a JIPC {@code catalog} answer: each entry's type, schema (if declared) and doc. */
    public static MessageCatalog fromBroker(List<org.robograph.jipc.protocol.ServerFrame.CatalogEntry> entries) {
        ObjectMapper m = new ObjectMapper();
        com.fasterxml.jackson.databind.node.ObjectNode root = m.createObjectNode();
        com.fasterxml.jackson.databind.node.ArrayNode list = root.putArray("types");
        for (var e : entries) {
            com.fasterxml.jackson.databind.node.ObjectNode t = list.addObject();
            t.put("type", e.type());
            if (e.doc() != null && !e.doc().isEmpty()) {
                t.put("doc", e.doc());
            }
            e.schema().ifPresent(raw -> {
                try {
                    t.set("schema", m.readTree(raw.bytes()));
                } catch (IOException ex) {
                    throw new IllegalArgumentException("type '" + e.type() + "': schema is not JSON", ex);
                }
            });
        }
        return parse(root.toString());
    }

    public static MessageCatalog empty() {
        return new MessageCatalog(new TreeMap<>());
    }

    /** The catalog shipped with the IDE: the message types the standard library uses. */
    public static MessageCatalog builtIn() {
        try (InputStream in = MessageCatalog.class.getResourceAsStream("/org/robograph/ide/default-catalog.json")) {
            return parse(new String(in.readAllBytes(), java.nio.charset.StandardCharsets.UTF_8));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    public static MessageCatalog read(Path file) throws IOException {
        try {
            return parse(Files.readString(file));
        } catch (IllegalArgumentException e) {
            throw new IOException(file + ": " + e.getMessage(), e);
        }
    }

    /** Parses the catalog JSON; a malformed document or field type is an {@link IllegalArgumentException}. */
    public static MessageCatalog parse(String json) {
        JsonNode root;
        try {
            root = new ObjectMapper().readTree(json);
        } catch (IOException e) {
            throw new IllegalArgumentException("catalog is not JSON: " + e.getMessage(), e);
        }
        JsonNode list = root == null ? null : root.get("types");
        if (list == null || !list.isArray()) {
            throw new IllegalArgumentException("catalog has no \"types\" list");
        }
        Map<String, MessageType> types = new TreeMap<>();
        for (JsonNode t : list) {
            String name = t.path("type").asText("");
            if (name.isEmpty()) {
                throw new IllegalArgumentException("catalog entry without \"type\"");
            }
            JsonNode schema = t.get("schema");
            Map<String, ValueType> fields = new LinkedHashMap<>();
            List<String> required = new ArrayList<>();
            if (schema != null && schema.isObject()) {
                Iterator<Map.Entry<String, JsonNode>> it = schema.path("fields").fields();
                while (it.hasNext()) {
                    Map.Entry<String, JsonNode> f = it.next();
                    String typeName = f.getValue().isTextual() ? f.getValue().asText() : f.getValue().path("type").asText("any");
                    fields.put(f.getKey(), ValueType.fromXmlName(typeName).orElseThrow(() ->
                            new IllegalArgumentException("type '" + name + "' field '" + f.getKey()
                                    + "': unknown field type '" + typeName + "'")));
                }
                schema.path("required").forEach(r -> required.add(r.asText()));
            }
            Optional<String> doc = t.hasNonNull("doc") ? Optional.of(t.get("doc").asText()) : Optional.empty();
            types.put(name, new MessageType(name, fields, required, doc, schema != null && schema.isObject()));
        }
        return new MessageCatalog(types);
    }

    public Optional<MessageType> type(String name) {
        return Optional.ofNullable(types.get(name));
    }

    public List<String> typeNames() {
        return List.copyOf(types.keySet());
    }
}
