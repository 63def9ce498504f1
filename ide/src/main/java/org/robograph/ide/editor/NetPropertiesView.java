package org.robograph.ide.editor;

import javafx.collections.ListChangeListener;
import javafx.collections.ObservableList;
import javafx.geometry.Insets;
import javafx.scene.control.Button;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.ScrollPane;
import javafx.scene.control.TextArea;
import javafx.scene.control.TextField;
import javafx.scene.layout.GridPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.VBox;
import org.robograph.nets.model.ValueType;

/** The net-level panel (name, description, parameters, variables), over {@link NetPropertiesViewModel}. */
public final class NetPropertiesView extends ScrollPane {

    public NetPropertiesView(NetPropertiesViewModel vm) {
        setId("net-properties");
        setFitToWidth(true);
        setFocusTraversable(false);
        TextField name = Forms.field("net-name", vm.nameProperty(), null);
        TextArea description = new TextArea();
        description.setId("net-description");
        description.setPrefRowCount(3);
        description.setWrapText(true);
        description.textProperty().bindBidirectional(vm.descriptionProperty());
        GridPane params = new GridPane();
        GridPane vars = new GridPane();
        vm.parameters().addListener((ListChangeListener<DeclarationRow>) c -> rows(params, vm.parameters(), "param"));
        vm.variables().addListener((ListChangeListener<DeclarationRow>) c -> rows(vars, vm.variables(), "var"));
        rows(params, vm.parameters(), "param");
        rows(vars, vm.variables(), "var");
        Button addParam = new Button("Add parameter");
        addParam.setId("net-add-param");
        addParam.setOnAction(e -> vm.addParameter());
        Button addVar = new Button("Add variable");
        addVar.setId("net-add-var");
        addVar.setOnAction(e -> vm.addVariable());
        Button apply = new Button("Apply");
        apply.setId("net-apply");
        apply.setOnAction(e -> vm.apply());
        Button revert = new Button("Revert");
        revert.setOnAction(e -> vm.reload());
        VBox box = new VBox(6, new Label("Name"), name, new Label("Description"), description,
                new Label("Parameters (name, type, default)"), params, addParam,
                new Label("Variables (name, type, initial value)"), vars, addVar,
                Forms.problem("net-problem", vm.problemProperty()), new HBox(6, apply, revert));
        box.setPadding(new Insets(8));
        setContent(box);
    }

    private static void rows(GridPane grid, ObservableList<DeclarationRow> rows, String prefix) {
        grid.getChildren().clear();
        grid.setHgap(4);
        grid.setVgap(3);
        for (int i = 0; i < rows.size(); i++) {
            DeclarationRow r = rows.get(i);
            TextField n = Forms.field(prefix + "-name-" + i, r.nameProperty(), null);
            n.setPrefColumnCount(7);
            ComboBox<ValueType> type = new ComboBox<>();
            type.setId(prefix + "-type-" + i);
            type.getItems().setAll(ValueType.values());
            type.valueProperty().bindBidirectional(r.typeProperty());
            TextField e = Forms.field(prefix + "-expr-" + i, r.expressionProperty(), null);
            e.setPrefColumnCount(7);
            Button remove = new Button("x");
            int index = i;
            remove.setOnAction(ev -> rows.remove(index));
            grid.addRow(i, n, type, e, remove);
        }
    }
}
