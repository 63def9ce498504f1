package org.robograph.nets.model;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/** A place: holds zero or one mark; its actions run each time it is entered. */
public record Place(String id, String name, boolean marked, boolean isFinal,
                    Optional<Position> position, List<Action> actions) {
    public Place {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(position, "position");
        actions = List.copyOf(actions);
    }
}
