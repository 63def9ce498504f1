package org.robograph.ide.app;

import java.io.IOException;
import java.util.Optional;
import java.util.concurrent.atomic.AtomicReference;
import javafx.application.Application;
import javafx.scene.Scene;
import javafx.stage.Stage;
import org.robograph.ide.editor.DialogPrompts;
import org.robograph.ide.editor.EditorViewModel;
import org.robograph.ide.editor.MessageCatalog;
import org.robograph.ide.editor.RecentFiles;
import org.robograph.nets.library.NetLibrary;

/** The JavaFX application: builds the view models and the window from the {@link StartOptions}. */
public final class IdeApplication extends Application {
    private static final AtomicReference<StartOptions> OPTIONS = new AtomicReference<>(StartOptions.none());
    /** One daemon thread for the editor's analyses, so that the FX thread never explores a state space. */
    private static final java.util.concurrent.ExecutorService ANALYSIS =
            java.util.concurrent.Executors.newSingleThreadExecutor(r -> {
                Thread t = new Thread(r, "robograph-analysis");
                t.setDaemon(true);
                return t;
            });

    /** Sets the options the next launch uses (the CLI calls this before {@code launch}). */
    public static void configure(StartOptions options) {
        OPTIONS.set(options);
    }

    @Override
    public void start(Stage stage) throws IOException {
        StartOptions options = OPTIONS.get();
        buildInto(stage, options);
        stage.show();
    }

    /** Builds the shell into {@code stage} (not shown); used by the application and by UI tests. */
    public static MainView buildInto(Stage stage, StartOptions options) throws IOException {
        MessageCatalog catalog = options.catalog().isPresent() ? MessageCatalog.read(options.catalog().get())
                : MessageCatalog.builtIn();
        EditorViewModel editor = new EditorViewModel(catalog, NetLibrary.builtIn(), new DialogPrompts(() -> stage),
                RecentFiles.inUserHome(), ANALYSIS, javafx.application.Platform::runLater);
        options.file().ifPresent(editor::open);
        MainViewModel vm = new MainViewModel(editor, options);
        MainView view = new MainView(vm);
        options.monitor().ifPresent(a -> {
            Optional.ofNullable(System.getenv("ROBOGRAPH_TOKEN")).ifPresent(vm.monitor().settings().tokenProperty()::set);
            vm.monitor().connectWithSettings();
        });
        stage.setScene(new Scene(view, 1200, 800));
        stage.titleProperty().bind(vm.titleProperty());
        stage.setOnCloseRequest(e -> {
            if (!vm.requestClose()) {
                e.consume();
            } else {
                vm.monitor().close();
                vm.playback().close();
            }
        });
        return view;
    }
}
