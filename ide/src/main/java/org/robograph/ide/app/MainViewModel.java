package org.robograph.ide.app;

import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import org.robograph.ide.editor.EditorViewModel;
import org.robograph.ide.monitor.BrokerSettingsStore;
import org.robograph.ide.monitor.MonitorViewModel;
import org.robograph.ide.playback.PlaybackViewModel;

/** The shell: which mode is shown, and the window title. */
public final class MainViewModel {
    private final EditorViewModel editor;
    private final StartOptions options;
    private final ObjectProperty<Mode> mode = new SimpleObjectProperty<>(Mode.EDITOR);
    private final StringProperty title = new SimpleStringProperty();
    private final PlaybackViewModel playback = new PlaybackViewModel();
    private final MonitorViewModel monitor;
    private final RunCommands run;

    public MainViewModel(EditorViewModel editor, StartOptions options) {
        this(editor, options, javafx.application.Platform::runLater, BrokerSettingsStore.inUserHome());
    }

    /** {@code ui}: how broker events reach the monitor's state (the FX thread in the application). */
    public MainViewModel(EditorViewModel editor, StartOptions options, java.util.concurrent.Executor ui) {
        this(editor, options, ui, BrokerSettingsStore.inMemory());
    }

    /** {@code settings}: where the monitor remembers its broker address, name and token. */
    public MainViewModel(EditorViewModel editor, StartOptions options, java.util.concurrent.Executor ui,
                         BrokerSettingsStore settings) {
        this.editor = editor;
        this.monitor = new MonitorViewModel(ui, settings);
        options.monitor().ifPresent(monitor.settings().addressProperty()::set);
        this.run = new RunCommands(editor, monitor, mode, editor.library());
        this.options = options;
        mode.set(options.initialMode());
        if (!options.logs().isEmpty()) {
            try {
                playback.open(options.logs());
            } catch (java.io.IOException | RuntimeException e) {
                playback.statusProperty().set("Cannot open " + options.logs() + ": " + e.getMessage());
            }
        }
        title.bind(javafx.beans.binding.Bindings.createStringBinding(() -> mode.get() == Mode.EDITOR
                ? editor.titleProperty().get() : mode.get().label() + " - RoboGraph", mode, editor.titleProperty()));
    }

    public EditorViewModel editor() {
        return editor;
    }

    public MonitorViewModel monitor() {
        return monitor;
    }

    /** Run on a dispatcher, Offline run, and the live catalog for the palette. */
    public RunCommands run() {
        return run;
    }

    public StartOptions options() {
        return options;
    }

    public PlaybackViewModel playback() {
        return playback;
    }

    public ObjectProperty<Mode> modeProperty() {
        return mode;
    }

    public StringProperty titleProperty() {
        return title;
    }

    /** The placeholder text for a mode not written yet, naming what was asked for on the command line. */
    public String placeholderText(Mode m) {
        String asked = switch (m) {
            case MONITOR, PLAY_LOGGER, EDITOR -> "";
        };
        return m.notAvailableText() + asked;
    }

    /** Whether the window may close (asks about unsaved changes). */
    public boolean requestClose() {
        return editor.confirmDiscard();
    }
}
