package org.robograph.ide.monitor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;

class TaskRequestsTest {
    @Test
    void argumentsAreJsonOrNameValuePairs() {
        assertThat(TaskRequests.parseArgs("x=1, y=2.5, name=kitchen, on=true, pts=[1,2]"))
                .containsExactly(Map.entry("x", 1), Map.entry("y", 2.5), Map.entry("name", "kitchen"), Map.entry("on", true),
                        Map.entry("pts", List.of(1, 2)));
        assertThat(TaskRequests.parseArgs("{\"x\": 1}")).containsExactly(Map.entry("x", 1));
        assertThat(TaskRequests.parseArgs("  ")).isEmpty();
        assertThatThrownBy(() -> TaskRequests.parseArgs("x")).hasMessageContaining("not name=value");
    }

    @Test
    void payloadsAreTheDispatchersFields() {
        assertThat(TaskRequests.run("GO_POINT", "g", Map.of("x", 1), 3, "serial")).containsExactly(Map.entry("net", "GO_POINT"),
                Map.entry("id", "g"), Map.entry("priority", 3), Map.entry("mode", "serial"), Map.entry("args", Map.of("x", 1)));
        assertThat(TaskRequests.cancel("g", Optional.empty(), "why")).containsOnlyKeys("id", "reason");
        assertThat(TaskRequests.cancel("g", Optional.of(4), "why")).containsEntry("priority", 4);
    }
}
