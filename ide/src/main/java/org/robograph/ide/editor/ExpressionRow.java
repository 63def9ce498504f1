package org.robograph.ide.editor;

import java.util.List;
import java.util.function.Function;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;

/**
 * One row of a form: a name (a message field, a sub-net argument, "seconds"...) and an expression,
 * checked on every change; {@link #problemProperty()} is empty when the expression is fine.
 */
public final class ExpressionRow {
    private final String name;
    private final String hint;
    private final boolean required;
    private final StringProperty value = new SimpleStringProperty("");
    private final StringProperty problem = new SimpleStringProperty("");

    public ExpressionRow(String name, String hint, boolean required, String initial,
                         Function<String, List<String>> checker) {
        this.name = name;
        this.hint = hint;
        this.required = required;
        value.addListener((o, a, v) -> problem.set(problemOf(v, checker)));
        value.set(initial);
        problem.set(problemOf(initial, checker));
    }

    private String problemOf(String v, Function<String, List<String>> checker) {
        if (v == null || v.isBlank()) {
            return required ? "required" : "";
        }
        return String.join("; ", checker.apply(v));
    }

    public String name() {
        return name;
    }

    /** The field's type or a short doc, shown beside the name. */
    public String hint() {
        return hint;
    }

    public boolean required() {
        return required;
    }

    public StringProperty valueProperty() {
        return value;
    }

    public StringProperty problemProperty() {
        return problem;
    }

    public boolean isBlank() {
        return value.get() == null || value.get().isBlank();
    }
}
