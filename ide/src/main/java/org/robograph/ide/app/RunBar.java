package org.robograph.ide.app;

import java.io.File;
import javafx.scene.control.Button;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.TextField;
import javafx.scene.layout.HBox;
import javafx.stage.FileChooser;

/**
 * In the Editor mode, next to the mode switcher: Run the open net on a dispatcher the monitor knows
 * (arguments as {@code x=1, y=2}), or Offline run it on an events file; what happened on the right.
 */
final class RunBar extends HBox {
    RunBar(MainViewModel vm) {
        super(6);
        RunCommands run = vm.run();
        ComboBox<String> dispatcher = new ComboBox<>(vm.monitor().dispatchers());
        dispatcher.setId("run-dispatcher");
        dispatcher.setPromptText("dispatcher (connect the monitor)");
        TextField args = new TextField();
        args.setId("run-args");
        args.setPrefColumnCount(12);
        args.setPromptText("args: x=1, y=2");
        args.focusedProperty().addListener((o, was, now) -> {
            if (now && args.getText().isBlank()) {
                args.setText(run.argumentTemplate());
            }
        });
        Button start = new Button("Run");
        start.setId("run-on-dispatcher");
        start.setOnAction(e -> run.run(dispatcher.getValue(), args.getText(), 0, "parallel"));
        Button offline = new Button("Offline run...");
        offline.setId("run-offline");
        offline.setOnAction(e -> {
            FileChooser fc = new FileChooser();
            fc.setTitle("Events file for the offline run");
            File f = fc.showOpenDialog(getScene() == null ? null : getScene().getWindow());
            if (f != null) {
                run.offlineRun(f.toPath(), args.getText());
            }
        });
        Label status = new Label();
        status.setId("run-status");
        status.textProperty().bind(run.statusProperty());
        getChildren().addAll(new Label("   "), dispatcher, args, start, offline, status);
        visibleProperty().bind(vm.modeProperty().isEqualTo(Mode.EDITOR));
        managedProperty().bind(visibleProperty());
    }
}
