package org.robograph.ide.monitor;

import java.util.Optional;
import java.util.function.Supplier;
import javafx.collections.ListChangeListener;
import javafx.scene.control.Button;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.TextField;
import javafx.scene.control.ToolBar;
import javafx.scene.layout.VBox;

/**
 * The operator's actions under the tabs: cancel the selected task (with an optional priority that
 * outranks another owner), start a task on a dispatcher with arguments; the outcome below, as the
 * dispatcher or the broker gave it.
 */
final class OperatorBar extends VBox {
    OperatorBar(MonitorViewModel vm, Supplier<Optional<MonitoredInstance>> selected) {
        TextField cancelPriority = new TextField();
        cancelPriority.setId("monitor-cancel-priority");
        cancelPriority.setPromptText("priority");
        cancelPriority.setPrefColumnCount(4);
        Button cancel = new Button("Cancel task");
        cancel.setId("monitor-cancel");
        cancel.setOnAction(e -> selected.get().ifPresentOrElse(
                i -> vm.cancelTask(i, integer(cancelPriority.getText())),
                () -> vm.actionResultProperty().set("Select a task's tab to cancel it.")));

        ComboBox<String> dispatcher = new ComboBox<>(vm.dispatchers());
        dispatcher.setId("monitor-start-dispatcher");
        dispatcher.setPromptText("dispatcher");
        vm.dispatchers().addListener((ListChangeListener<String>) c -> {
            if (dispatcher.getValue() == null && !vm.dispatchers().isEmpty()) {
                dispatcher.setValue(vm.dispatchers().get(0));
            }
        });
        ComboBox<String> net = new ComboBox<>();
        net.setId("monitor-start-net");
        net.setEditable(true);
        net.setPromptText("net");
        net.setOnShowing(e -> net.getItems().setAll(vm.knownNets()));
        TextField id = new TextField();
        id.setId("monitor-start-id");
        id.setPromptText("id (optional)");
        id.setPrefColumnCount(7);
        TextField args = new TextField();
        args.setId("monitor-start-args");
        args.setPromptText("args: x=1, y=2");
        args.setPrefColumnCount(14);
        TextField priority = new TextField("0");
        priority.setId("monitor-start-priority");
        priority.setPrefColumnCount(3);
        ComboBox<String> mode = new ComboBox<>();
        mode.getItems().setAll("parallel", "serial");
        mode.setValue("parallel");
        mode.setId("monitor-start-mode");
        Button start = new Button("Start task");
        start.setId("monitor-start");
        start.setOnAction(e -> {
            String d = dispatcher.getValue();
            String n = net.getEditor().getText();
            if (d == null || n == null || n.isBlank()) {
                vm.actionResultProperty().set("Choose a dispatcher and a net to start.");
                return;
            }
            vm.startTask(d, n.strip(), id.getText(), args.getText(), integer(priority.getText()).orElse(0), mode.getValue());
        });
        Label result = new Label();
        result.setId("monitor-action-result");
        result.textProperty().bind(vm.actionResultProperty());
        getChildren().addAll(new ToolBar(cancel, cancelPriority, new Label("  Start"), dispatcher, net, id, args,
                new Label("priority"), priority, mode, start), result);
    }

    private static Optional<Integer> integer(String text) {
        try {
            return text == null || text.isBlank() ? Optional.empty() : Optional.of(Integer.parseInt(text.strip()));
        } catch (NumberFormatException e) {
            return Optional.empty();
        }
    }
}
