package org.robograph.ide.editor;

import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Optional;
import org.robograph.nets.model.ValueType;

/** One message type of the catalog: its fields (name to type, in schema order), the required ones and a doc line. */
public record MessageType(String type, Map<String, ValueType> fields, List<String> required, Optional<String> doc,
                          boolean hasSchema) {
    public MessageType {
        Objects.requireNonNull(type, "type");
        fields = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(fields));
        required = List.copyOf(required);
        Objects.requireNonNull(doc, "doc");
    }
}
