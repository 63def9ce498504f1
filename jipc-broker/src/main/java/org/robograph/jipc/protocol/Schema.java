package org.robograph.jipc.protocol;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.databind.JsonNode;

import java.io.IOException;
import java.util.HashMap;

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

        /** The same for a value starting with token {@code t}; {@code whole}: a float token's value is integral. */
        boolean accepts(JsonToken t, boolean whole) {
            return switch (this) {
                case NUMBER -> t == JsonToken.VALUE_NUMBER_INT || t == JsonToken.VALUE_NUMBER_FLOAT;
                case INTEGER -> t == JsonToken.VALUE_NUMBER_INT || (t == JsonToken.VALUE_NUMBER_FLOAT && whole);
                case STRING -> t == JsonToken.VALUE_STRING;
                case BOOLEAN -> t == JsonToken.VALUE_TRUE || t == JsonToken.VALUE_FALSE;
                case LIST -> t == JsonToken.START_ARRAY;
                case MAP -> t == JsonToken.START_OBJECT;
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

    /**
     * Like {@link #violation(JsonNode)} on the data's JSON text, without building a tree or converting
     * numbers: the broker checks every publish of a type with a schema, and reading robot poses into
     * trees of doubles was a quarter of its I/O thread's time. Only the top-level fields are looked at
     * (their token kind; a value is read only for an {@code integer} field written as a fraction); a field
     * given twice counts with its last value, as in the tree.
     *
     * @throws IOException when the object is not valid JSON
     */
    public Optional<String> violation(JsonParser p) throws IOException {
        Map<String, JsonToken> seen = new HashMap<>();
        Map<String, Boolean> fractionIsWhole = new HashMap<>();
        if (p.nextToken() == JsonToken.START_OBJECT) {
            for (JsonToken t = p.nextToken(); t == JsonToken.FIELD_NAME; t = p.nextToken()) {
                String name = p.currentName();
                JsonToken v = p.nextToken();
                FieldType type = fields.get(name);
                if (type != null || required.contains(name)) {
                    seen.put(name, v);
                    if (type == FieldType.INTEGER && v == JsonToken.VALUE_NUMBER_FLOAT) {
                        double d = p.getDoubleValue();
                        fractionIsWhole.put(name, d == Math.rint(d));
                    }
                }
                p.skipChildren();
            }
        }
        for (String name : required) {
            JsonToken v = seen.get(name);
            if (v == null || v == JsonToken.VALUE_NULL) {
                return Optional.of("field '" + name + "' is required");
            }
        }
        for (Map.Entry<String, FieldType> e : fields.entrySet()) {
            JsonToken v = seen.get(e.getKey());
            if (v != null && v != JsonToken.VALUE_NULL && !e.getValue().accepts(v, fractionIsWhole.getOrDefault(e.getKey(), false))) {
                return Optional.of("field '" + e.getKey() + "': expected " + e.getValue().wireName() + ", got " + kind(v));
            }
        }
        return Optional.empty();
    }

    /** The JSON node type a token starts, as the tree form names it. */
    private static String kind(JsonToken t) {
        return switch (t) {
            case START_OBJECT -> "object";
            case START_ARRAY -> "array";
            case VALUE_STRING -> "string";
            case VALUE_NUMBER_INT, VALUE_NUMBER_FLOAT -> "number";
            case VALUE_TRUE, VALUE_FALSE -> "boolean";
            case VALUE_NULL -> "null";
            default -> t.name().toLowerCase(Locale.ROOT);
        };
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
