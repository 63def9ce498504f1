package org.robograph.ide.app;

import java.util.EnumMap;
import java.util.Map;
import javafx.scene.Node;
import javafx.scene.control.ToggleButton;
import javafx.scene.control.ToggleGroup;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.HBox;
import org.robograph.ide.editor.EditorView;
import org.robograph.ide.monitor.MonitorView;
import org.robograph.ide.playback.PlaybackView;

/** The window's content: the mode switcher on top, the current mode below. */
public final class MainView extends BorderPane {
    private final Map<Mode, Node> views = new EnumMap<>(Mode.class);
    private final EditorView editorView;

    public MainView(MainViewModel vm) {
        setId("main");
        editorView = new EditorView(vm.editor());
        views.put(Mode.EDITOR, editorView);
        views.put(Mode.PLAY_LOGGER, new PlaybackView(vm.playback()));
        views.put(Mode.MONITOR, new MonitorView(vm.monitor()));
        for (Mode m : Mode.values()) {
            if (!m.available()) {
                views.put(m, new PlaceholderView(m, vm.placeholderText(m)));
            }
        }
        ToggleGroup group = new ToggleGroup();
        HBox switcher = new HBox(2);
        switcher.setId("mode-switcher");
        switcher.setStyle("-fx-padding: 4; -fx-background-color: #e5e7eb;");
        for (Mode m : Mode.values()) {
            ToggleButton b = new ToggleButton(m.label() + (m.available() ? "" : " (not available yet)"));
            b.setId("mode-" + m.name().toLowerCase().replace('_', '-'));
            b.setToggleGroup(group);
            b.setSelected(vm.modeProperty().get() == m);
            b.setOnAction(e -> {
                vm.modeProperty().set(m);
                b.setSelected(true);
            });
            vm.modeProperty().addListener((o, a, now) -> b.setSelected(now == m));
            switcher.getChildren().add(b);
        }
        switcher.getChildren().add(new RunBar(vm));
        setTop(switcher);
        setCenter(views.get(vm.modeProperty().get()));
        vm.modeProperty().addListener((o, a, m) -> setCenter(views.get(m)));
    }

    public EditorView editorView() {
        return editorView;
    }
}
