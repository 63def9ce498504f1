package org.robograph.ide.editor;

import java.util.List;
import java.util.Optional;
import java.util.function.Supplier;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import org.robograph.ide.editor.document.Edits;
import org.robograph.ide.editor.document.NetHeader;
import org.robograph.ide.editor.document.UndoStack;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

/**
 * The net-level panel: name, description, parameters and variables, edited as a draft and written
 * back by {@link #apply()} as one undoable command.
 */
public final class NetPropertiesViewModel {
    private final Supplier<UndoStack> stack;
    private final StringProperty name = new SimpleStringProperty("");
    private final StringProperty description = new SimpleStringProperty("");
    private final ObservableList<DeclarationRow> parameters = FXCollections.observableArrayList();
    private final ObservableList<DeclarationRow> variables = FXCollections.observableArrayList();
    private final StringProperty problem = new SimpleStringProperty("");

    public NetPropertiesViewModel(Supplier<UndoStack> stack) {
        this.stack = stack;
    }

    /** Re-reads the header from the document. */
    public void reload() {
        NetHeader h = stack.get().document().header();
        name.set(h.name());
        description.set(h.description().orElse(""));
        parameters.setAll(h.parameters().stream().map(p -> new DeclarationRow(p.name(), p.type(),
                p.defaultValue().map(Expr::source).orElse(""))).toList());
        variables.setAll(h.variables().stream().map(v -> new DeclarationRow(v.name(), v.type(),
                v.initial().map(Expr::source).orElse(""))).toList());
        problem.set("");
    }

    public void addParameter() {
        parameters.add(new DeclarationRow("p" + (parameters.size() + 1), ValueType.NUMBER, ""));
    }

    public void addVariable() {
        variables.add(new DeclarationRow(variables.isEmpty() ? Variable.RETURN : "v" + (variables.size() + 1),
                ValueType.STRING, ""));
    }

    /** Writes the draft to the document; false (with {@link #problemProperty()}) if a name is blank. */
    public boolean apply() {
        if (name.get().isBlank()) {
            problem.set("the net needs a name");
            return false;
        }
        if (parameters.stream().anyMatch(r -> r.nameProperty().get().isBlank())
                || variables.stream().anyMatch(r -> r.nameProperty().get().isBlank())) {
            problem.set("every parameter and variable needs a name");
            return false;
        }
        List<Parameter> ps = parameters.stream().map(r -> new Parameter(r.nameProperty().get().strip(),
                r.typeProperty().get(), expr(r))).toList();
        List<Variable> vs = variables.stream().map(r -> new Variable(r.nameProperty().get().strip(),
                r.typeProperty().get(), expr(r))).toList();
        NetHeader before = stack.get().document().header();
        NetHeader after = new NetHeader(name.get().strip(),
                description.get().isBlank() ? Optional.empty() : Optional.of(description.get().strip()), ps, vs);
        if (!after.equals(before)) {
            stack.get().execute(Edits.header("change net properties", before, after));
        }
        problem.set("");
        return true;
    }

    private static Optional<Expr> expr(DeclarationRow r) {
        String e = r.expressionProperty().get();
        return e == null || e.isBlank() ? Optional.empty() : Optional.of(Expr.of(e.strip()));
    }

    public StringProperty nameProperty() {
        return name;
    }

    public StringProperty descriptionProperty() {
        return description;
    }

    public ObservableList<DeclarationRow> parameters() {
        return parameters;
    }

    public ObservableList<DeclarationRow> variables() {
        return variables;
    }

    public StringProperty problemProperty() {
        return problem;
    }
}
