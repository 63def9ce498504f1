package org.robograph.ide.editor;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import org.robograph.nets.model.ValueType;

/** A parameter or variable row of the net panel: name, type and the default / initial expression. */
public final class DeclarationRow {
    private final StringProperty name = new SimpleStringProperty("");
    private final ObjectProperty<ValueType> type = new SimpleObjectProperty<>(ValueType.ANY);
    private final StringProperty expression = new SimpleStringProperty("");

    public DeclarationRow(String name, ValueType type, String expression) {
        this.name.set(name);
        this.type.set(type);
        this.expression.set(expression);
    }

    public StringProperty nameProperty() {
        return name;
    }

    public ObjectProperty<ValueType> typeProperty() {
        return type;
    }

    /** The default (parameters) or the initial value (variables); blank for none. */
    public StringProperty expressionProperty() {
        return expression;
    }
}
