package org.robograph.dispatch;

import org.robograph.nets.model.PetriNet;

/** The canonical text of a net: its XML when the nets module can write it, else the model's own text. */
final class NetText {
    private NetText() {
    }

    static String of(PetriNet net) {
        return net.toString();
    }
}
