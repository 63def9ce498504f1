package org.robograph.ide.app;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.ide.editor.EditorPrompts;
import org.robograph.ide.editor.EditorViewModel;
import org.robograph.ide.editor.MessageCatalog;
import org.robograph.ide.editor.OfflineRun;
import org.robograph.ide.editor.RecentFiles;
import org.robograph.ide.monitor.BrokerSettingsStore;
import org.robograph.nets.library.NetLibrary;

/** Offline run of the open net on an events file, animated by the player; no broker, no toolkit. */
class RunCommandsTest {
    @TempDir
    Path tmp;

    static final class NoPrompts implements EditorPrompts {
        @Override
        public Unsaved unsavedChanges(String netName) {
            return Unsaved.DISCARD;
        }

        @Override
        public Optional<Path> chooseFileToOpen() {
            return Optional.empty();
        }

        @Override
        public Optional<Path> chooseFileToSave(String suggestedName) {
            return Optional.empty();
        }

        @Override
        public void showError(String title, String message) {
            throw new AssertionError(title + ": " + message);
        }
    }

    static MainViewModel goPointOpen(Path dir, java.util.concurrent.Executor ui) {
        EditorViewModel editor = new EditorViewModel(MessageCatalog.builtIn(), NetLibrary.builtIn(), new NoPrompts(),
                new RecentFiles(dir.resolve("recent.txt")));
        editor.openNet(NetLibrary.builtIn().find("GO_POINT").orElseThrow());
        return new MainViewModel(editor, StartOptions.none(), ui, BrokerSettingsStore.inMemory());
    }

    @Test
    void anOfflineRunPlaysTheTopLevelFiringsOnTheCanvas() throws Exception {
        MainViewModel main = goPointOpen(tmp, Runnable::run);
        Path events = tmp.resolve("reached.events");
        Files.writeString(events, """
                {"at": 0.5, "type": "navigator_plan", "from": "local/nav", "data": {"ok": true}}
                {"at": 3, "type": "autonomous_stopped", "from": "local/nav", "data": {"reached": true}}
                """);
        OfflineRun.Result r = main.run().offlineRun(events, "x=1, y=2");
        assertThat(r.fired()).containsExactly("path", "stop");
        assertThat(r.summary()).contains("ended ok").contains("2 firings");
        assertThat(r.trace()).isNotBlank();
        var player = main.editor().analysis().player();
        assertThat(player.sequence()).containsExactly("path", "stop");
        assertThat(player.playingProperty().get()).isTrue();
        player.last();
        assertThat(player.currentMarking()).containsExactly("end");
        assertThat(main.run().statusProperty().get()).contains("playing on the canvas");
    }

    @Test
    void anOfflineRunThatCannotStartSaysWhy() throws Exception {
        MainViewModel main = goPointOpen(tmp, Runnable::run);
        Path events = tmp.resolve("none.events");
        Files.writeString(events, "");
        OfflineRun.Result r = main.run().offlineRun(events, "x=1");
        assertThat(r.summary()).contains("not started").contains("y");
        assertThat(r.fired()).isEmpty();
        assertThat(main.run().offlineRun(tmp.resolve("missing.events"), "").summary()).startsWith("Offline run:");
    }

    @Test
    void theRunFieldOffersTheNetsParameters() {
        assertThat(goPointOpen(tmp, Runnable::run).run().argumentTemplate()).isEqualTo("x=, y=, timeout=");
        assertThat(goPointOpen(tmp, Runnable::run).run().run(null, "", 0, "parallel").join().text())
                .contains("choose a dispatcher");
    }
}
