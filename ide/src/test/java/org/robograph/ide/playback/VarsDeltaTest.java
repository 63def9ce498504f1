package org.robograph.ide.playback;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.robograph.dispatch.runner.Json;

class VarsDeltaTest {
    @Test
    void topLevelFieldsKeepTheirValuesAsJsonText() {
        assertThat(VarsDelta.split("{\"n\":5, \"p\":{\"x\":[1,2],\"y\":\"a,}\"},\"s\":\"q\\\"}\"}"))
                .containsExactly(Map.entry("n", "5"), Map.entry("p", "{\"x\":[1,2],\"y\":\"a,}\"}"),
                        Map.entry("s", "\"q\\\"}\""));
        assertThat(VarsDelta.split("{}")).isEmpty();
    }

    @Test
    void namesWithEscapesGoThroughJackson() {
        assertThat(VarsDelta.split("{\"a\\\"b\":1}")).containsExactly(Map.entry("a\"b", "1"));
    }

    @ParameterizedTest
    @ValueSource(strings = {"5", "-12", "2147483647", "12345678901", "1.5", "true", "false", "\"text\"", "\"a\\nb\"",
            "[1,\"x\"]", "{\"k\":[]}", "0"})
    void valuesReadBackAsJacksonWouldTypeThem(String json) {
        assertThat(VarsDelta.value(json)).isEqualTo(Json.tryRead(json).orElseThrow());
    }

    @Test
    void nullAndNonJsonText() {
        assertThat(VarsDelta.value("null")).isNull();
        assertThat(VarsDelta.value("not json")).isEqualTo("not json");
        assertThat(VarsDelta.value("[\"a\"]")).isEqualTo(List.of("a"));
    }
}
