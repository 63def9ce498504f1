package org.robograph.jipc.protocol;

import com.fasterxml.jackson.databind.JsonNode;

import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/**
 * A message type's declared schema: {@code {"fields": {"x": "number", ...}, "required": [...]}}.
 * Fields not listed are allowed; a listed field must have its declared JSON type; required fields must
 * be present and not null.
 */
public record Schema(Map<String, FieldType> fields, List<String> required) {
    /** The field types of JIPC.md. */
    public enum FieldType {
        NUMBER, INTEGER, STRING, BOOLEAN, LIST, MAP, ANY;

        /** The wire spelling ({@code number}, {@code list}...). */
        public String wireName() {
            return name().toLowerCase(Locale.ROOT);
        }

        boolean accepts(JsonNode v) {
            return switch (this) {
                case NUMBER -> v.isNumber();
                case INTEGER -> v.isIntegralNumber() || (v.isNumber() && v.asDouble() == Math.rint(v.asDouble()));
                case STRING -> v.isTextual();
                case BOOLEAN -> v.isBoolean();
                case LIST -> v.isArray();
                case MAP -> v.isObject();
                case ANY -> true;
            };
        }
    }

    public Schema {
        fields = Map.copyOf(fields);
        required = List.copyOf(required);
    }

    /** Reads a schema from its JSON form; throws {@link ProtocolException} {@code invalid_schema}. */
    public static Schema fromJson(JsonNode node, String ref) throws ProtocolException {
        if (!node.isObject()) {
            throw new ProtocolException(ErrorCode.INVALID_SCHEMA, "schema must be an object", ref);
        }
        Map<String, FieldType> fields = new LinkedHashMap<>();
        JsonNode f = node.path("fields");
        if (!f.isMissingNode() && !f.isObject()) {
            throw new ProtocolException(ErrorCode.INVALID_SCHEMA, "schema.fields must be an object", ref);
        }
        for (Iterator<Map.Entry<String, JsonNode>> it = f.fields(); it.hasNext(); ) {
            Map.Entry<String, JsonNode> e = it.next();
            FieldType t = null;
            if (e.getValue().isTextual()) {
                try {
                    t = FieldType.valueOf(e.getValue().asText().toUpperCase(Locale.ROOT));
                } catch (IllegalArgumentException ignored) {
                    t = null;
                }
            }
            if (t == null) {
                throw new ProtocolException(ErrorCode.INVALID_SCHEMA,
                        "field '" + e.getKey() + "': unknown type " + e.getValue(), ref);
            }
            fields.put(e.getKey(), t);
        }
        JsonNode r = node.path("required");
        List<String> required = new java.util.ArrayList<>();
        if (!r.isMissingNode()) {
            if (!r.isArray()) {
                throw new ProtocolException(ErrorCode.INVALID_SCHEMA, "schema.required must be a list", ref);
            }
            for (JsonNode n : r) {
                if (!n.isTextual()) {
                    throw new ProtocolException(ErrorCode.INVALID_SCHEMA, "schema.required holds a non-string", ref);
                }
                required.add(n.asText());
            }
        }
        return new Schema(fields, required);
    }

    /** Empty when {@code data} conforms, else a message naming the first offending field. */
    public Optional<String> violation(JsonNode data) {
        for (String name : required) {
            JsonNode v = data.get(name);
            if (v == null || v.isNull()) {
                return Optional.of("field '" + name + "' is required");
            }
        }
        for (Map.Entry<String, FieldType> e : fields.entrySet()) {
            JsonNode v = data.get(e.getKey());
            if (v != null && !v.isNull() && !e.getValue().accepts(v)) {
                return Optional.of("field '" + e.getKey() + "': expected " + e.getValue().wireName()
                        + ", got " + v.getNodeType().name().toLowerCase(Locale.ROOT));
            }
        }
        return Optional.empty();
    }
}
