package org.robograph.ide.editor.document;

import java.util.List;
import java.util.Objects;
import java.util.Optional;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.Trigger;

/** A transition in the editor document. */
public record TransitionNode(String id, String name, double x, double y, int priority,
                             Optional<Trigger> trigger, Optional<Expr> guard, List<Action> actions)
        implements NetNode {
    public TransitionNode {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(trigger, "trigger");
        Objects.requireNonNull(guard, "guard");
        actions = List.copyOf(actions);
    }

    public static TransitionNode at(String id, double x, double y) {
        return new TransitionNode(id, id, x, y, 0, Optional.empty(), Optional.empty(), List.of());
    }

    @Override
    public TransitionNode at(double nx, double ny) {
        return new TransitionNode(id, name, nx, ny, priority, trigger, guard, actions);
    }

    @Override
    public TransitionNode withId(String newId) {
        return new TransitionNode(newId, name, x, y, priority, trigger, guard, actions);
    }

    public TransitionNode withName(String newName) {
        return new TransitionNode(id, newName, x, y, priority, trigger, guard, actions);
    }

    public TransitionNode withPriority(int p) {
        return new TransitionNode(id, name, x, y, p, trigger, guard, actions);
    }

    public TransitionNode withTrigger(Optional<Trigger> t) {
        return new TransitionNode(id, name, x, y, priority, t, guard, actions);
    }

    public TransitionNode withGuard(Optional<Expr> g) {
        return new TransitionNode(id, name, x, y, priority, trigger, g, actions);
    }

    public TransitionNode withActions(List<Action> a) {
        return new TransitionNode(id, name, x, y, priority, trigger, guard, a);
    }

    @Override
    public ElementKey key() {
        return ElementKey.transition(id);
    }
}
