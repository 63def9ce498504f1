package org.robograph.nets.model;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/** What a place does on entry, or a transition when it fires; run in document order. */
public sealed interface Action {

    /** Publish a message; the payload is the {@code fields}, or the map that {@code data} yields. */
    record Publish(String type, Optional<Expr> to, List<NamedExpr> fields, Optional<Expr> data) implements Action {
        public Publish {
            Objects.requireNonNull(type, "type");
            Objects.requireNonNull(to, "to");
            fields = List.copyOf(fields);
            Objects.requireNonNull(data, "data");
        }

        public static Publish of(String type, NamedExpr... fields) {
            return new Publish(type, Optional.empty(), List.of(fields), Optional.empty());
        }
    }

    record SetVariable(String variable, Expr value) implements Action {
        public SetVariable {
            Objects.requireNonNull(variable, "variable");
            Objects.requireNonNull(value, "value");
        }
    }

    /** Starts (or restarts) the instance timer {@code name}. */
    record StartTimer(String name, Expr seconds) implements Action {
        public StartTimer {
            Objects.requireNonNull(name, "name");
            Objects.requireNonNull(seconds, "seconds");
        }
    }

    record StopTimer(String name) implements Action {
        public StopTimer {
            Objects.requireNonNull(name, "name");
        }
    }

    /** Requests a run of the library net {@code net}; without {@code to} it is a child of this instance. */
    record RunNet(String net, Optional<Expr> id, Optional<Expr> to, Optional<RunMode> mode,
                  Optional<Expr> priority, List<NamedExpr> args) implements Action {
        public RunNet {
            Objects.requireNonNull(net, "net");
            Objects.requireNonNull(id, "id");
            Objects.requireNonNull(to, "to");
            Objects.requireNonNull(mode, "mode");
            Objects.requireNonNull(priority, "priority");
            args = List.copyOf(args);
        }
    }

    record CancelNet(Expr id) implements Action {
        public CancelNet {
            Objects.requireNonNull(id, "id");
        }
    }

    /** A line in the dispatcher log. */
    record LogMessage(Expr message) implements Action {
        public LogMessage {
            Objects.requireNonNull(message, "message");
        }
    }
}
