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
 * (a file, or later the live JIPC {@code catalog} answer).
 */
public final class MessageCatalog {
    private final Map<String, MessageType> types;

    private MessageCatalog(Map<String, MessageType> types) {
        this.types = types;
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
