package org.robograph.ide.editor;

import javafx.beans.binding.Bindings;
import javafx.beans.binding.BooleanBinding;
import javafx.collections.ListChangeListener;
import javafx.geometry.Insets;
import javafx.scene.Node;
import javafx.scene.control.Button;
import javafx.scene.control.CheckBox;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.ListView;
import javafx.scene.control.ScrollPane;
import javafx.scene.control.Separator;
import javafx.scene.control.TextField;
import javafx.scene.layout.GridPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;
import javafx.scene.layout.VBox;
import org.robograph.nets.model.ArcKind;

/** The property panel of the selected element, over {@link PropertiesViewModel}. */
public final class PropertiesView extends ScrollPane {
    private final PropertiesViewModel vm;
    private final GridPane formRows = new GridPane();

    public PropertiesView(PropertiesViewModel vm) {
        this.vm = vm;
        setId("properties");
        setFitToWidth(true);
        setFocusTraversable(false);
        VBox box = new VBox(6);
        box.setPadding(new Insets(8));

        Label nothing = new Label("Select one element to edit it.");
        show(nothing, vm.kindProperty().isEqualTo(PropertiesViewModel.Kind.NONE)
                .or(vm.kindProperty().isEqualTo(PropertiesViewModel.Kind.MULTIPLE)));

        BooleanBinding isNode = vm.kindProperty().isEqualTo(PropertiesViewModel.Kind.PLACE)
                .or(vm.kindProperty().isEqualTo(PropertiesViewModel.Kind.TRANSITION));
        BooleanBinding isPlace = vm.kindProperty().isEqualTo(PropertiesViewModel.Kind.PLACE);
        BooleanBinding isTransition = vm.kindProperty().isEqualTo(PropertiesViewModel.Kind.TRANSITION);
        BooleanBinding isArc = vm.kindProperty().isEqualTo(PropertiesViewModel.Kind.ARC);

        Label kind = new Label();
        kind.setStyle("-fx-font-weight: bold;");
        kind.textProperty().bind(Bindings.createStringBinding(() -> switch (vm.kindProperty().get()) {
            case PLACE -> "Place";
            case TRANSITION -> "Transition";
            case ARC -> "Arc";
            case MULTIPLE -> "Several elements";
            case NONE -> "";
        }, vm.kindProperty()));

        GridPane node = grid();
        node.addRow(0, new Label("Id"), Forms.field("prop-id", vm.idProperty(), vm::commitId));
        node.add(Forms.problem("prop-id-problem", vm.idProblemProperty()), 1, 1);
        node.addRow(2, new Label("Name"), Forms.field("prop-name", vm.nameProperty(), vm::commitName));
        show(node, isNode);

        CheckBox marked = new CheckBox("Initially marked");
        marked.setId("prop-marked");
        marked.selectedProperty().bindBidirectional(vm.markedProperty());
        marked.setOnAction(e -> vm.commitMarked());
        CheckBox fin = new CheckBox("Final");
        fin.setId("prop-final");
        fin.selectedProperty().bindBidirectional(vm.finalProperty());
        fin.setOnAction(e -> vm.commitFinal());
        HBox place = new HBox(12, marked, fin);
        show(place, isPlace);

        GridPane transition = grid();
        transition.addRow(0, new Label("Priority"), Forms.field("prop-priority", vm.priorityProperty(),
                vm::commitPriority));
        javafx.scene.control.ToggleGroup triggerGroup = new javafx.scene.control.ToggleGroup();
        HBox trigger = new HBox(8);
        for (PropertiesViewModel.TriggerKind k : PropertiesViewModel.TriggerKind.values()) {
            javafx.scene.control.RadioButton b = new javafx.scene.control.RadioButton(
                    k.name().charAt(0) + k.name().substring(1).toLowerCase());
            b.setId("prop-trigger-" + k.name().toLowerCase());
            b.setToggleGroup(triggerGroup);
            b.setSelected(vm.triggerKindProperty().get() == k);
            vm.triggerKindProperty().addListener((o, a, now) -> b.setSelected(now == k));
            b.setOnAction(e -> {
                vm.triggerKindProperty().set(k);
                vm.commitTrigger();
            });
            trigger.getChildren().add(b);
        }
        transition.addRow(1, new Label("Trigger"), trigger);
        ComboBox<String> type = new ComboBox<>();
        type.setId("prop-trigger-name");
        type.setEditable(true);
        type.getItems().setAll(vm.messageTypes());
        type.valueProperty().bindBidirectional(vm.triggerNameProperty());
        type.setOnAction(e -> vm.commitTrigger());
        type.setMaxWidth(Double.MAX_VALUE);
        Label typeLabel = new Label();
        typeLabel.textProperty().bind(Bindings.when(vm.triggerKindProperty()
                .isEqualTo(PropertiesViewModel.TriggerKind.TIMER)).then("Timer").otherwise("Message"));
        transition.addRow(2, typeLabel, type);
        TextField from = Forms.field("prop-trigger-from", vm.triggerFromProperty(), vm::commitTrigger);
        from.setPromptText("sender pattern (optional)");
        transition.addRow(3, new Label("From"), from);
        transition.addRow(4, new Label("Guard"), Forms.field("prop-guard", vm.guardProperty(), vm::commitGuard));
        transition.add(Forms.problem("prop-guard-problem", vm.guardProblemProperty()), 1, 5);
        show(transition, isTransition);
        BooleanBinding immediate = vm.triggerKindProperty().isEqualTo(PropertiesViewModel.TriggerKind.IMMEDIATE);
        type.disableProperty().bind(immediate);
        from.disableProperty().bind(vm.triggerKindProperty().isNotEqualTo(PropertiesViewModel.TriggerKind.MESSAGE));

        ComboBox<ArcKind> arcKind = new ComboBox<>();
        arcKind.setId("prop-arc-kind");
        arcKind.getItems().setAll(ArcKind.values());
        arcKind.valueProperty().bindBidirectional(vm.arcKindProperty());
        arcKind.setOnAction(e -> vm.commitArcKind());
        HBox arc = new HBox(8, new Label("Kind"), arcKind);
        show(arc, isArc);

        VBox actions = actionsSection();
        show(actions, isNode);

        box.getChildren().addAll(kind, nothing, node, place, transition, arc, actions);
        setContent(box);
    }

    private VBox actionsSection() {
        ListView<String> list = new ListView<>(vm.actions());
        list.setId("actions");
        list.setPrefHeight(100);
        list.getSelectionModel().selectedIndexProperty().addListener((o, a, i) -> {
            if (i.intValue() >= 0 && i.intValue() != vm.actionIndexProperty().get()) {
                vm.editAction(i.intValue());
            }
        });
        javafx.scene.layout.FlowPane add = new javafx.scene.layout.FlowPane(4, 4);
        add.setId("action-add");
        add.getChildren().add(new Label("Add:"));
        for (ActionKind k : ActionKind.values()) {
            Button b = new Button(k.label());
            b.setId("action-add-" + k.name().toLowerCase().replace('_', '-'));
            b.setStyle("-fx-font-size: 11px;");
            b.setOnAction(e -> vm.newAction(k));
            add.getChildren().add(b);
        }
        Button remove = new Button("Remove");
        remove.setId("action-remove");
        remove.setOnAction(e -> vm.removeAction(list.getSelectionModel().getSelectedIndex()));
        Button up = new Button("Up");
        up.setOnAction(e -> vm.moveAction(list.getSelectionModel().getSelectedIndex(), -1));
        Button down = new Button("Down");
        down.setOnAction(e -> vm.moveAction(list.getSelectionModel().getSelectedIndex(), 1));
        HBox buttons = new HBox(4, remove, up, down);

        ActionFormViewModel form = vm.actionForm();
        Label formTitle = new Label();
        formTitle.setStyle("-fx-font-weight: bold;");
        formTitle.textProperty().bind(Bindings.createStringBinding(() -> form.kindProperty().get().label(),
                form.kindProperty()));
        ComboBox<String> target = new ComboBox<>();
        target.setId("action-target");
        target.setEditable(true);
        target.setMaxWidth(Double.MAX_VALUE);
        target.valueProperty().bindBidirectional(form.targetProperty());
        target.setOnAction(e -> {
            if (target.getValue() != null) {
                form.chooseTarget(target.getValue());
            }
        });
        form.kindProperty().addListener((o, a, k) -> target.getItems().setAll(form.targetChoices()));
        target.getItems().setAll(form.targetChoices());
        formRows.setHgap(6);
        formRows.setVgap(3);
        form.rows().addListener((ListChangeListener<ExpressionRow>) c -> rebuildRows(form));
        Button apply = new Button("Apply");
        apply.setId("action-apply");
        apply.setDefaultButton(false);
        apply.setOnAction(e -> vm.applyAction());
        VBox formBox = new VBox(4, formTitle, new HBox(6, new Label("Name / type"), target),
                Forms.problem("action-problem", form.problemProperty()), formRows, apply);
        HBox.setHgrow(target, Priority.ALWAYS);
        show(formBox, vm.actionIndexProperty().greaterThanOrEqualTo(0));
        return new VBox(6, new Separator(), new Label("Actions"), list, add, buttons, formBox);
    }

    private void rebuildRows(ActionFormViewModel form) {
        formRows.getChildren().clear();
        int r = 0;
        for (ExpressionRow row : form.rows()) {
            Label name = new Label(row.name() + (row.required() ? " *" : ""));
            name.setTooltip(new javafx.scene.control.Tooltip(row.hint()));
            TextField value = Forms.field("row-" + row.name(), row.valueProperty(), null);
            value.setPromptText(row.hint());
            GridPane.setHgrow(value, Priority.ALWAYS);
            formRows.addRow(r++, name, value);
            formRows.add(Forms.problem("row-problem-" + row.name(), row.problemProperty()), 1, r++);
        }
    }

    private static GridPane grid() {
        GridPane g = new GridPane();
        g.setHgap(6);
        g.setVgap(4);
        javafx.scene.layout.ColumnConstraints c0 = new javafx.scene.layout.ColumnConstraints();
        javafx.scene.layout.ColumnConstraints c1 = new javafx.scene.layout.ColumnConstraints();
        c1.setHgrow(Priority.ALWAYS);
        g.getColumnConstraints().addAll(c0, c1);
        return g;
    }

    private static void show(Node n, javafx.beans.value.ObservableBooleanValue when) {
        n.visibleProperty().bind(when);
        n.managedProperty().bind(n.visibleProperty());
    }
}
