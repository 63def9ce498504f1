package org.robograph.ide.editor.analysis;

import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/** Small nets with known analysis answers, shared by the analysis tests. */
public final class TypicalNets {
    /**
     * {@code a} (marked) -t1-> {@code b}; from {@code b} either {@code finish} -> {@code end} (final) or
     * {@code t2} -> {@code c}, where nothing is enabled: a deadlock after {@code [t1, t2]}.
     */
    public static final String STUCK_XML = """
            <?xml version="1.0" encoding="UTF-8"?>
            <net xmlns="urn:robograph:net:1" name="STUCK">
              <places>
                <place id="a" name="A" marked="true" x="100" y="60"/>
                <place id="b" name="B" x="100" y="180"/>
                <place id="c" name="C" x="40" y="300"/>
                <place id="end" name="END" final="true" x="200" y="300"/>
              </places>
              <transitions>
                <transition id="t1" name="T1" x="100" y="120"/>
                <transition id="t2" name="T2" x="40" y="240"/>
                <transition id="finish" name="FINISH" x="200" y="240"/>
              </transitions>
              <arcs>
                <arc from="a" to="t1"/>
                <arc from="t1" to="b"/>
                <arc from="b" to="t2"/>
                <arc from="t2" to="c"/>
                <arc from="b" to="finish"/>
                <arc from="finish" to="end"/>
              </arcs>
            </net>
            """;

    private TypicalNets() {
    }

    public static PetriNet stuck() {
        return NetReader.read(STUCK_XML, "STUCK");
    }
}
