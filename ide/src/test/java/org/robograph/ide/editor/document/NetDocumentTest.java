package org.robograph.ide.editor.document;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;
import org.robograph.nets.xml.NetWriter;

class NetDocumentTest {

    @ParameterizedTest
    @ValueSource(strings = {"GO_POINT", "GO_POINT_SIMPLE", "SHOW_POINT", "PATROL"})
    void everyLibraryNetRoundTripsThroughTheDocument(String name) {
        NetLibrary library = NetLibrary.builtIn();
        PetriNet net = library.find(name).orElseThrow();

        PetriNet back = NetDocument.fromNet(net).toNet();

        assertThat(back).isEqualTo(net);
        assertThat(NetWriter.write(back)).isEqualTo(NetWriter.write(net));
        assertThat(NetReader.read(NetWriter.write(back), name)).isEqualTo(net);
    }

    @ParameterizedTest
    @ValueSource(strings = {"GO_POINT", "PATROL"})
    void libraryNetsArePositioned(String name) {
        NetDocument doc = NetDocument.fromNet(NetLibrary.builtIn().find(name).orElseThrow());
        assertThat(doc.hasUnpositionedNodes()).isFalse();
    }
}
