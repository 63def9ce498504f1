package org.robograph.ide.editor;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.Function;
import java.util.function.Supplier;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import org.robograph.nets.expr.DeclaredNames;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.model.ValueType;

/**
 * The form of one action being edited: its kind, the name it acts on (message type, variable, timer,
 * net) and one {@link ExpressionRow} per expression. A publish shows a row per field of the chosen
 * catalog type; a run shows a row per parameter of the chosen library net. {@link #toAction()}
 * builds the edited action; blank optional rows are left out.
 */
public final class ActionFormViewModel {
    private final MessageCatalog catalog;
    private final NetLibrary library;
    private final Supplier<DeclaredNames> declared;
    private final Supplier<Optional<MessageType>> triggerMessage;
    private final ObjectProperty<ActionKind> kind = new SimpleObjectProperty<>(ActionKind.PUBLISH);
    private final StringProperty target = new SimpleStringProperty("");
    private final StringProperty problem = new SimpleStringProperty("");
    private final ObservableList<ExpressionRow> rows = FXCollections.observableArrayList();
    private Optional<RunMode> runMode = Optional.empty();

    public ActionFormViewModel(MessageCatalog catalog, NetLibrary library, Supplier<DeclaredNames> declared,
                               Supplier<Optional<MessageType>> triggerMessage) {
        this.catalog = catalog;
        this.library = library;
        this.declared = declared;
        this.triggerMessage = triggerMessage;
    }

    public ObjectProperty<ActionKind> kindProperty() {
        return kind;
    }

    /** The message type (publish), variable (set), timer name (timers) or net name (run). */
    public StringProperty targetProperty() {
        return target;
    }

    /** A problem with the target or schema (e.g. a required field missing); empty when none. */
    public StringProperty problemProperty() {
        return problem;
    }

    public ObservableList<ExpressionRow> rows() {
        return rows;
    }

    public List<String> targetChoices() {
        return switch (kind.get()) {
            case PUBLISH -> catalog.typeNames();
            case RUN -> List.copyOf(library.names());
            default -> List.of();
        };
    }

    private Function<String, List<String>> checker() {
        return src -> ExpressionChecker.check(src, declared.get(), triggerMessage.get());
    }

    /** Fills the form from an existing action. */
    public void load(Action a) {
        kind.set(ActionKind.of(a));
        runMode = a instanceof Action.RunNet r ? r.mode() : Optional.empty();
        Map<String, String> values = new LinkedHashMap<>();
        if (a instanceof Action.Publish p) {
            target.set(p.type());
            p.to().ifPresent(e -> values.put("to", e.source()));
            p.fields().forEach(f -> values.put(f.name(), f.value().source()));
            p.data().ifPresent(e -> values.put("data", e.source()));
        } else if (a instanceof Action.SetVariable s) {
            target.set(s.variable());
            values.put("value", s.value().source());
        } else if (a instanceof Action.StartTimer s) {
            target.set(s.name());
            values.put("seconds", s.seconds().source());
        } else if (a instanceof Action.StopTimer s) {
            target.set(s.name());
        } else if (a instanceof Action.RunNet r) {
            target.set(r.net());
            r.id().ifPresent(e -> values.put("id", e.source()));
            r.to().ifPresent(e -> values.put("to", e.source()));
            r.priority().ifPresent(e -> values.put("priority", e.source()));
            r.args().forEach(f -> values.put(f.name(), f.value().source()));
        } else if (a instanceof Action.CancelNet c) {
            target.set("");
            values.put("id", c.id().source());
        } else if (a instanceof Action.LogMessage l) {
            target.set("");
            values.put("message", l.message().source());
        }
        rebuild(values);
    }

    /** Starts a new action of {@code k} with default target (first catalog type, first library net). */
    public void start(ActionKind k) {
        kind.set(k);
        List<String> choices = targetChoices();
        target.set(k == ActionKind.SET ? "return" : k == ActionKind.START_TIMER || k == ActionKind.STOP_TIMER
                ? "timer" : choices.isEmpty() ? "" : choices.get(0));
        rebuild(Map.of());
    }

    /** Changes the target (message type or net) and rebuilds the rows, keeping values already typed. */
    public void chooseTarget(String t) {
        Map<String, String> values = currentValues();
        target.set(t);
        rebuild(values);
    }

    private Map<String, String> currentValues() {
        Map<String, String> values = new LinkedHashMap<>();
        rows.forEach(r -> values.put(r.name(), r.valueProperty().get()));
        return values;
    }

    private void rebuild(Map<String, String> values) {
        List<ExpressionRow> list = new ArrayList<>();
        Map<String, String> rest = new LinkedHashMap<>(values);
        rest.values().removeIf(v -> v == null || v.isBlank());
        Function<String, List<String>> check = checker();
        switch (kind.get()) {
            case PUBLISH -> {
                list.add(new ExpressionRow("to", "receiver (optional)", false, take(rest, "to"), check));
                Optional<MessageType> type = catalog.type(target.get());
                type.ifPresent(t -> t.fields().forEach((f, vt) -> list.add(new ExpressionRow(f, vt.xmlName(),
                        t.required().contains(f), take(rest, f), check))));
                rest.remove("data");
                for (Map.Entry<String, String> e : rest.entrySet()) {
                    list.add(new ExpressionRow(e.getKey(), type.isPresent() ? "not in the catalog" : "field", false,
                            e.getValue(), check));
                }
                if (values.containsKey("data")) {
                    list.add(new ExpressionRow("data", "map", false, values.get("data"), check));
                }
            }
            case SET -> list.add(new ExpressionRow("value", "expression", true, take(rest, "value"), check));
            case START_TIMER -> list.add(new ExpressionRow("seconds", "number", true, take(rest, "seconds"), check));
            case STOP_TIMER -> {
            }
            case RUN -> {
                Optional<PetriNet> net = library.find(target.get());
                for (String opt : List.of("id", "to", "priority")) {
                    list.add(new ExpressionRow(opt, "optional", false, take(rest, opt), check));
                }
                net.ifPresent(n -> n.parameters().forEach(p -> list.add(new ExpressionRow(p.name(), hint(p),
                        p.defaultValue().isEmpty(), take(rest, p.name()), check))));
                rest.forEach((k, v) -> list.add(new ExpressionRow(k, "not a parameter", false, v, check)));
            }
            case CANCEL -> list.add(new ExpressionRow("id", "task id", true, take(rest, "id"), check));
            case LOG -> list.add(new ExpressionRow("message", "expression", true, take(rest, "message"), check));
        }
        rows.setAll(list);
        updateProblem();
    }

    private static String hint(Parameter p) {
        return p.type().xmlName() + p.defaultValue().map(d -> " = " + d.source()).orElse("");
    }

    private static String take(Map<String, String> values, String key) {
        String v = values.remove(key);
        return v == null ? "" : v;
    }

    private void updateProblem() {
        String p = "";
        if (kind.get() == ActionKind.PUBLISH && catalog.type(target.get()).isEmpty() && !catalog.typeNames().isEmpty()) {
            p = "message type '" + target.get() + "' is not in the catalog";
        } else if (kind.get() == ActionKind.RUN && library.find(target.get()).isEmpty()) {
            p = "no net '" + target.get() + "' in the library";
        } else if (target.get().isBlank() && kind.get() != ActionKind.CANCEL && kind.get() != ActionKind.LOG) {
            p = "a name is required";
        }
        problem.set(p);
    }

    /** True when no row and no target has a problem. */
    public boolean isValid() {
        updateProblem();
        return problem.get().isEmpty() && rows.stream().allMatch(r -> r.problemProperty().get().isEmpty());
    }

    /** The action as the form describes it. */
    public Action toAction() {
        Map<String, String> v = new LinkedHashMap<>();
        rows.forEach(r -> {
            if (!r.isBlank()) {
                v.put(r.name(), r.valueProperty().get().strip());
            }
        });
        String t = target.get().strip();
        return switch (kind.get()) {
            case PUBLISH -> {
                Optional<Expr> to = opt(v.remove("to"));
                Optional<Expr> data = opt(v.remove("data"));
                yield new Action.Publish(t, to, named(v), data);
            }
            case SET -> new Action.SetVariable(t, Expr.of(v.getOrDefault("value", "")));
            case START_TIMER -> new Action.StartTimer(t, Expr.of(v.getOrDefault("seconds", "")));
            case STOP_TIMER -> new Action.StopTimer(t);
            case RUN -> {
                Optional<Expr> id = opt(v.remove("id"));
                Optional<Expr> to = opt(v.remove("to"));
                Optional<Expr> priority = opt(v.remove("priority"));
                yield new Action.RunNet(t, id, to, runMode, priority, named(v));
            }
            case CANCEL -> new Action.CancelNet(Expr.of(v.getOrDefault("id", "")));
            case LOG -> new Action.LogMessage(Expr.of(v.getOrDefault("message", "")));
        };
    }

    private static Optional<Expr> opt(String s) {
        return s == null ? Optional.empty() : Optional.of(Expr.of(s));
    }

    private static List<NamedExpr> named(Map<String, String> v) {
        List<NamedExpr> out = new ArrayList<>();
        v.forEach((k, e) -> out.add(NamedExpr.of(k, e)));
        return out;
    }

    /** The value types the net-level panel offers. */
    public static List<ValueType> valueTypes() {
        return List.of(ValueType.values());
    }
}
