package org.robograph.jipc.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.core.JsonParser;
import java.io.IOException;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.junit.jupiter.api.Test;

class SchemaTest {
    private static final Schema SCHEMA = new Schema(Map.of("x", Schema.FieldType.NUMBER, "id", Schema.FieldType.INTEGER,
            "name", Schema.FieldType.STRING, "ok", Schema.FieldType.BOOLEAN, "path", Schema.FieldType.LIST,
            "goal", Schema.FieldType.MAP, "any", Schema.FieldType.ANY), List.of("x"));

    private static Optional<String> streaming(String json) throws IOException {
        try (JsonParser p = Json.MAPPER.getFactory().createParser(json)) {
            return SCHEMA.violation(p);
        }
    }

    private static Optional<String> tree(String json) throws IOException {
        return SCHEMA.violation(Json.MAPPER.readTree(json));
    }

    /** The broker validates by streaming; it must say exactly what the tree form says. */
    @ParameterizedTest
    @ValueSource(strings = {
        "{\"x\": 1.5}",
        "{\"x\": 3}",
        "{\"x\": 0.30000000000000004, \"name\": \"r1\", \"ok\": true, \"path\": [[1, 2], [3, 4]], \"goal\": {\"x\": 1}}",
        "{}",
        "{\"x\": null}",
        "{\"y\": 1}",
        "{\"x\": \"1\"}",
        "{\"x\": 1, \"id\": 2}",
        "{\"x\": 1, \"id\": 2.0}",
        "{\"x\": 1, \"id\": 2.5}",
        "{\"x\": 1, \"id\": \"2\"}",
        "{\"x\": 1, \"name\": 7}",
        "{\"x\": 1, \"ok\": \"yes\"}",
        "{\"x\": 1, \"path\": {\"a\": 1}}",
        "{\"x\": 1, \"goal\": [1]}",
        "{\"x\": 1, \"any\": [1, {\"deep\": [true]}], \"other\": {\"x\": \"not checked\"}}",
        "{\"x\": 1, \"name\": null}",
        "{\"x\": \"first\", \"x\": 2}",
        "{\"x\": 2, \"x\": \"last\"}",
        "[1, 2]",
    })
    void streamingValidationAgreesWithTheTree(String json) throws IOException {
        assertThat(streaming(json)).isEqualTo(tree(json));
    }

    @Test
    void violationNamesTheFieldAndTheKindFound() throws IOException {
        assertThat(streaming("{\"x\": 1, \"path\": \"a\"}")).contains("field 'path': expected list, got string");
        assertThat(streaming("{\"name\": \"a\"}")).contains("field 'x' is required");
    }

    @Test
    void brokenJsonIsAnError() {
        assertThatThrownBy(() -> streaming("{\"x\": 1, \"path\": [1, }")).isInstanceOf(IOException.class);
    }
}
