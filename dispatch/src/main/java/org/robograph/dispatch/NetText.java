package org.robograph.dispatch;

import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetWriter;

/** The canonical text of a net: its XML as the nets module writes it. */
public final class NetText {
    private NetText() {
    }

    public static String of(PetriNet net) {
        return NetWriter.write(net);
    }
}
