package org.robograph.ide.editor.document;

import java.util.List;
import org.robograph.nets.model.Action;

/** A place or a transition as the editor holds it: always positioned (centre, canvas units). */
public sealed interface NetNode permits PlaceNode, TransitionNode {
    String id();

    String name();

    double x();

    double y();

    List<Action> actions();

    NetNode at(double x, double y);

    NetNode withId(String id);

    ElementKey key();
}
