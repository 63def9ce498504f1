package org.robograph.nets.model;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/** A transition: fires on its trigger (or at once, when it has none) if enabled and its guard holds. */
public record Transition(String id, String name, Optional<Position> position, int priority,
                         Optional<Trigger> trigger, Optional<Expr> guard, List<Action> actions) {
    public Transition {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(position, "position");
        Objects.requireNonNull(trigger, "trigger");
        Objects.requireNonNull(guard, "guard");
        actions = List.copyOf(actions);
    }

    public boolean isImmediate() {
        return trigger.isEmpty();
    }
}
