package org.robograph.ide.playback;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import javafx.scene.Scene;
import javafx.scene.control.Label;
import javafx.scene.control.TabPane;
import javafx.stage.Stage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.robograph.ide.app.MainView;
import org.robograph.ide.app.MainViewModel;
import org.robograph.ide.app.Mode;
import org.robograph.ide.app.StartOptions;
import org.robograph.ide.editor.EditorPrompts;
import org.robograph.ide.editor.EditorViewModel;
import org.robograph.ide.editor.MessageCatalog;
import org.robograph.ide.editor.RecentFiles;
import org.robograph.nets.library.NetLibrary;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/** The Play-logger mode opened as {@code --play LOG} does, stepped with its buttons. */
@Tag("ui")
@ExtendWith(ApplicationExtension.class)
class PlaybackUiTest {
    MainViewModel main;
    Scene scene;

    @Start
    void start(Stage stage) throws Exception {
        Path dir = Files.createTempDirectory("rg-play");
        Path log = PlaybackViewModelTest.recordGoPoint(dir, "r1");
        EditorViewModel editor = new EditorViewModel(MessageCatalog.builtIn(), NetLibrary.builtIn(),
                new NoPrompts(), new RecentFiles(dir.resolve("recent.txt")));
        main = new MainViewModel(editor, new StartOptions(Optional.empty(), Optional.empty(), List.of(log), Optional.empty()));
        scene = new Scene(new MainView(main), 1000, 640);
        stage.setScene(scene);
        stage.show();
    }

    /** The editor is not used here: every prompt is answered "no". */
    static final class NoPrompts implements EditorPrompts {
        @Override
        public Unsaved unsavedChanges(String netName) {
            return Unsaved.CANCEL;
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

    @Test
    void opensInPlayLoggerModeAndStepsForwardAndBackWithTheButtons(FxRobot robot) {
        assertThat(main.modeProperty().get()).isEqualTo(Mode.PLAY_LOGGER);
        PlaybackViewModel vm = main.playback();
        assertThat(vm.eventCount()).isGreaterThan(3);
        while (vm.instances().isEmpty()) {
            robot.clickOn("#play-forward");
        }
        TabPane tabs = robot.lookup("#play-tabs").queryAs(TabPane.class);
        assertThat(tabs.getTabs()).singleElement().satisfies(t -> assertThat(t.getText()).contains("r1/dispatch g1")
                .contains("GO_POINT"));
        assertThat(vm.instance("r1/dispatch", "g1").orElseThrow().marking()).containsExactly("set_goal");
        robot.clickOn("#play-last");
        assertThat(vm.instance("r1/dispatch", "g1").orElseThrow().marking()).containsExactly("end");
        assertThat(robot.lookup("#play-position").queryAs(Label.class).getText()).startsWith("Event " + vm.eventCount());
        int end = vm.positionProperty().get();
        robot.clickOn("#play-back");
        assertThat(vm.positionProperty().get()).isEqualTo(end - 1);
        robot.clickOn("#play-first");
        assertThat(tabs.getTabs()).isEmpty();
    }

    @Test
    void aPlayedLogIsRenderedToANonBlankSnapshot(FxRobot robot) throws Exception {
        PlaybackViewModel vm = main.playback();
        robot.interact(() -> {
            vm.seek(0);
            while (!vm.instance("r1/dispatch", "g1").map(i -> i.marking().contains("go")).orElse(false)) {
                vm.stepForward();
            }
        });
        javafx.scene.image.WritableImage[] img = new javafx.scene.image.WritableImage[1];
        robot.interact(() -> img[0] = scene.snapshot(null));
        int w = (int) img[0].getWidth();
        int h = (int) img[0].getHeight();
        int[] argb = new int[w * h];
        img[0].getPixelReader().getPixels(0, 0, w, h, javafx.scene.image.PixelFormat.getIntArgbInstance(), argb, 0, w);
        Path dir = Path.of("target", "snapshots");
        Files.createDirectories(dir);
        Files.write(dir.resolve("play-logger-go-point.png"), org.robograph.ide.canvas.PngEncoder.encode(argb, w, h));
        assertThat(java.util.Arrays.stream(argb).distinct().count()).isGreaterThan(20);
    }

    @Test
    void theSliderShowsEventMarkersAndTheMarkerButtonsJumpBetweenThem(FxRobot robot) {
        PlaybackViewModel vm = main.playback();
        robot.clickOn("#play-first");
        javafx.scene.canvas.Canvas marks = robot.lookup("#play-markers").queryAs(javafx.scene.canvas.Canvas.class);
        assertThat(marks.getWidth()).isGreaterThan(100);
        javafx.scene.image.WritableImage[] img = new javafx.scene.image.WritableImage[1];
        robot.interact(() -> img[0] = marks.snapshot(null, null));
        javafx.scene.image.PixelReader px = img[0].getPixelReader();
        TimelineMarker start = vm.markers((int) Math.floor(marks.getWidth())).get(0);
        assertThat(start.kind()).isEqualTo(EventKind.STARTED);
        assertThat(px.getColor(start.bucket(), 4)).isEqualTo(TimelineMarks.color(EventKind.STARTED));
        assertThat(px.getColor(start.bucket() + 3, 4)).isNotEqualTo(TimelineMarks.color(EventKind.STARTED));
        robot.clickOn("#play-next-marker");
        assertThat(vm.positionProperty().get()).isEqualTo(vm.index().orElseThrow().markedEvents()[0] + 1);
        robot.clickOn("#play-next-marker");
        assertThat(vm.instance("r1/dispatch", "g1").orElseThrow().state()).isEqualTo("ended:ok");
    }
}
