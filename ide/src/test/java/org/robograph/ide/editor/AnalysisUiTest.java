package org.robograph.ide.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.Set;
import javafx.scene.Node;
import javafx.scene.control.ListCell;
import javafx.stage.Stage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.ide.app.MainView;
import org.robograph.ide.app.MainViewModel;
import org.robograph.ide.app.StartOptions;
import org.robograph.ide.editor.analysis.TypicalNets;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.nets.library.NetLibrary;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/** Analyze, pick the deadlock, step through its sequence: through the real controls, headless. */
@Tag("ui")
@ExtendWith(ApplicationExtension.class)
class AnalysisUiTest {
    @TempDir
    static Path dir;
    EditorViewModel editor;

    @Start
    void start(Stage stage) {
        editor = new EditorViewModel(MessageCatalog.builtIn(), NetLibrary.builtIn(), new StubPrompts(),
                new RecentFiles(dir.resolve("home/recent-files.txt")));
        MainView view = new MainView(new MainViewModel(editor, StartOptions.none()));
        stage.setScene(new javafx.scene.Scene(view, 1200, 800));
        stage.show();
    }

    @Test
    void deadlockIsPlayedOnTheCanvasStepByStep(FxRobot robot) {
        robot.interact(() -> editor.openNet(TypicalNets.stuck()));

        robot.clickOn("#analyze");
        Node deadlock = robot.lookup("#analysis-problems .list-cell")
                .match((ListCell<?> c) -> c.getText() != null && c.getText().startsWith("Deadlock")).query();
        robot.clickOn(deadlock);

        assertThat(editor.canvas().highlighted()).contains(ElementKey.place("c"));
        assertThat(editor.canvas().playedMarking()).contains(Set.of("a"));
        robot.clickOn("#player-forward");
        assertThat(editor.canvas().playedMarking()).contains(Set.of("b"));
        robot.clickOn("#player-forward");
        assertThat(editor.canvas().playedMarking()).contains(Set.of("c"));
        assertThat(robot.lookup("#player-position").queryLabeled().getText()).isEqualTo("Step 2 / 2: fired t2");
        assertThat(editor.document().places().stream().filter(p -> p.marked()).map(p -> p.id()))
                .containsExactly("a");
    }
}
