package org.robograph.ide.editor.document;

import java.util.List;
import java.util.Objects;
import org.robograph.nets.model.Action;

/** A place in the editor document. */
public record PlaceNode(String id, String name, double x, double y, boolean marked, boolean isFinal,
                        List<Action> actions) implements NetNode {
    public PlaceNode {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(name, "name");
        actions = List.copyOf(actions);
    }

    public static PlaceNode at(String id, double x, double y) {
        return new PlaceNode(id, id, x, y, false, false, List.of());
    }

    @Override
    public PlaceNode at(double nx, double ny) {
        return new PlaceNode(id, name, nx, ny, marked, isFinal, actions);
    }

    @Override
    public PlaceNode withId(String newId) {
        return new PlaceNode(newId, name, x, y, marked, isFinal, actions);
    }

    public PlaceNode withName(String newName) {
        return new PlaceNode(id, newName, x, y, marked, isFinal, actions);
    }

    public PlaceNode withMarked(boolean m) {
        return new PlaceNode(id, name, x, y, m, isFinal, actions);
    }

    public PlaceNode withFinal(boolean f) {
        return new PlaceNode(id, name, x, y, marked, f, actions);
    }

    public PlaceNode withActions(List<Action> a) {
        return new PlaceNode(id, name, x, y, marked, isFinal, a);
    }

    @Override
    public ElementKey key() {
        return ElementKey.place(id);
    }
}
