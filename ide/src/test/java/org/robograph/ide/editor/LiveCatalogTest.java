package org.robograph.ide.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.robograph.jipc.protocol.RawJson;
import org.robograph.jipc.protocol.ServerFrame.CatalogEntry;
import org.robograph.nets.model.ValueType;

/** The broker's catalog answer joins the palette: its types replace same-named ones, others stay. */
class LiveCatalogTest {
    @Test
    void brokerTypesJoinThePaletteAndTheEditorIsTold() {
        MessageCatalog palette = MessageCatalog.builtIn();
        int before = palette.typeNames().size();
        AtomicInteger told = new AtomicInteger();
        palette.onChange(told::incrementAndGet);
        MessageCatalog live = MessageCatalog.fromBroker(List.of(
                new CatalogEntry("set_goal", Optional.of(RawJson.of("{\"fields\":{\"x\":\"number\",\"y\":\"number\",\"frame\":\"string\"}}")),
                        false, "goal with frame", List.of("r1/dispatch"), List.of("r1/nav")),
                new CatalogEntry("beep", Optional.empty(), false, "", List.of(), List.of("r1/speaker"))));
        palette.mergeLive(live, "broker test");
        assertThat(told).hasValue(1);
        assertThat(palette.type("set_goal").orElseThrow().fields()).containsEntry("frame", ValueType.STRING);
        assertThat(palette.type("beep").orElseThrow().hasSchema()).isFalse();
        assertThat(palette.typeNames()).hasSize(before + 1);
        assertThat(palette.source()).startsWith("broker test (2 types live");
    }
}
