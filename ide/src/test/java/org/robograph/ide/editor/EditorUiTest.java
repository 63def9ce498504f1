package org.robograph.ide.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import javafx.geometry.Point2D;
import javafx.scene.Node;
import javafx.scene.input.KeyCode;
import javafx.scene.input.MouseButton;
import javafx.stage.Stage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.ide.app.MainView;
import org.robograph.ide.app.MainViewModel;
import org.robograph.ide.app.StartOptions;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/** The editor driven through its real controls, headless under Monocle. */
@Tag("ui")
@ExtendWith(ApplicationExtension.class)
class EditorUiTest {
    @TempDir
    static Path dir;
    final StubPrompts prompts = new StubPrompts();
    EditorViewModel editor;
    MainView view;

    @Start
    void start(Stage stage) {
        editor = new EditorViewModel(MessageCatalog.builtIn(), NetLibrary.builtIn(), prompts,
                new RecentFiles(dir.resolve("home/recent-files.txt")));
        view = new MainView(new MainViewModel(editor, StartOptions.none()));
        stage.setScene(new javafx.scene.Scene(view, 1200, 800));
        stage.show();
    }

    /** Screen point of world (x, y) on the canvas (the viewport starts at 1:1, no pan). */
    Point2D at(FxRobot robot, double x, double y) {
        Node canvas = robot.lookup("#net-canvas").query();
        return canvas.localToScreen(x, y);
    }

    void tool(FxRobot robot, String id) {
        robot.clickOn("#tool-" + id);
    }

    void clickAt(FxRobot robot, double x, double y) {
        robot.clickOn(at(robot, x, y), MouseButton.PRIMARY);
    }

    void dragAt(FxRobot robot, double x1, double y1, double x2, double y2) {
        robot.drag(at(robot, x1, y1), MouseButton.PRIMARY).moveTo(at(robot, (x1 + x2) / 2, (y1 + y2) / 2))
                .moveTo(at(robot, x2, y2)).release(MouseButton.PRIMARY);
    }

    /** Scrolls the panel that holds the node so that the node is in view, as a user would. */
    void reveal(FxRobot robot, String query) {
        Node n = robot.lookup(query).match(Node::isVisible).query();
        robot.interact(() -> {
            Node p = n.getParent();
            while (p != null && !(p instanceof javafx.scene.control.ScrollPane)) {
                p = p.getParent();
            }
            if (p instanceof javafx.scene.control.ScrollPane sp) {
                Node content = sp.getContent();
                double y = content.sceneToLocal(n.localToScene(n.getBoundsInLocal())).getMinY();
                double extra = content.getBoundsInLocal().getHeight() - sp.getViewportBounds().getHeight();
                sp.setVvalue(extra <= 0 ? 0 : Math.max(0, Math.min(1, (y - 20) / extra)));
            }
        });
        WaitForAsyncUtils.waitForFxEvents();
    }

    void clickIn(FxRobot robot, String query) {
        reveal(robot, query);
        robot.clickOn(query);
    }

    /** Replaces the text of a field by typing, then presses Enter. */
    void type(FxRobot robot, String query, String text) {
        reveal(robot, query);
        robot.clickOn(query).push(KeyCode.SHORTCUT, KeyCode.A);
        robot.write(text, 0).push(KeyCode.ENTER);
    }

    void select(FxRobot robot, double x, double y) {
        tool(robot, "select");
        clickAt(robot, x, y);
    }

    /** Waits (with a deadline, no sleep) until the condition holds on the FX thread. */
    static void waitUntil(java.util.concurrent.Callable<Boolean> condition) throws Exception {
        WaitForAsyncUtils.waitFor(10, TimeUnit.SECONDS, () -> WaitForAsyncUtils.asyncFx(condition).get());
    }

    void addAction(FxRobot robot, String kind) throws Exception {
        clickIn(robot, "#action-add-" + kind);
        waitUntil(() -> editor.properties().actionIndexProperty().get() >= 0);
    }

    void publish(FxRobot robot, String type, String... fieldValues) throws Exception {
        addAction(robot, "publish");
        type(robot, "#action-target .text-field", type);
        waitUntil(() -> type.equals(editor.properties().actionForm().targetProperty().get()));
        for (int i = 0; i < fieldValues.length; i += 2) {
            type(robot, "#row-" + fieldValues[i], fieldValues[i + 1]);
        }
        clickIn(robot, "#action-apply");
        waitUntil(() -> !editor.properties().actions().isEmpty());
    }

    @Test
    void buildGoPointSimpleByClickingSaveAndReload(FxRobot robot) throws Exception {
        long t0 = System.nanoTime();
        tool(robot, "place");
        clickAt(robot, 80, 60);
        clickAt(robot, 80, 160);
        clickAt(robot, 80, 260);
        tool(robot, "transition");
        clickAt(robot, 80, 110);
        clickAt(robot, 80, 210);
        tool(robot, "arc");
        dragAt(robot, 80, 60, 80, 110);
        dragAt(robot, 80, 110, 80, 160);
        dragAt(robot, 80, 160, 80, 210);
        dragAt(robot, 80, 210, 80, 260);
        assertThat(editor.document().arcs()).hasSize(4);

        select(robot, 80, 60);
        type(robot, "#prop-id", "set_goal");
        type(robot, "#prop-name", "Set Goal");
        clickIn(robot, "#prop-marked");
        publish(robot, "set_goal", "x", "params.x", "y", "params.y");

        select(robot, 80, 160);
        type(robot, "#prop-id", "go");
        type(robot, "#prop-name", "Go");
        publish(robot, "follow_path");

        select(robot, 80, 260);
        type(robot, "#prop-id", "end");
        type(robot, "#prop-name", "END");
        clickIn(robot, "#prop-final");

        select(robot, 80, 110);
        type(robot, "#prop-id", "path");
        type(robot, "#prop-name", "Path");
        clickIn(robot, "#prop-trigger-message");
        type(robot, "#prop-trigger-name .text-field", "navigator_plan");

        select(robot, 80, 210);
        type(robot, "#prop-id", "stop");
        type(robot, "#prop-name", "STOP");
        clickIn(robot, "#prop-trigger-message");
        type(robot, "#prop-trigger-name .text-field", "autonomous_stopped");
        addAction(robot, "set");
        type(robot, "#row-value", "msg.reached ? 'reached' : 'not_reached'");
        clickIn(robot, "#action-apply");

        robot.clickOn("Net");
        type(robot, "#net-name", "GO_POINT_SIMPLE");
        // a long free text: set through the view's own text area rather than typed key by key
        javafx.scene.control.TextArea description = robot.lookup("#net-description").query();
        robot.interact(() -> description.setText(
                "The paper's simple GO POINT: plan a path to (x, y), follow it, end when the base stops."));
        clickIn(robot, "#net-add-param");
        type(robot, "#param-name-0", "x");
        clickIn(robot, "#net-add-param");
        type(robot, "#param-name-1", "y");
        clickIn(robot, "#net-add-var");
        type(robot, "#var-expr-0", "'none'");
        clickIn(robot, "#net-apply");

        Path out = dir.resolve("go_point_simple.net.xml");
        prompts.toSave = out;
        robot.clickOn("File").clickOn("Save");
        WaitForAsyncUtils.waitForFxEvents();

        PetriNet saved = NetReader.read(out);
        PetriNet library = NetLibrary.builtIn().find("GO_POINT_SIMPLE").orElseThrow();
        assertThat(saved.places()).isEqualTo(library.places());
        assertThat(saved.transitions()).isEqualTo(library.transitions());
        assertThat(saved.arcs()).isEqualTo(library.arcs());
        assertThat(saved).isEqualTo(library);
        assertThat(Files.readString(out)).isEqualTo(org.robograph.nets.xml.NetWriter.write(library));

        robot.interact(() -> editor.newNet());
        robot.interact(() -> editor.open(out));
        assertThat(editor.document().toNet()).isEqualTo(library);
        System.out.printf("[EditorUiTest] built GO_POINT_SIMPLE through the UI in %d ms%n",
                TimeUnit.NANOSECONDS.toMillis(System.nanoTime() - t0));
    }

    @Test
    void undoAndRedoThroughTheToolbar(FxRobot robot) {
        tool(robot, "place");
        clickAt(robot, 100, 100);
        clickAt(robot, 200, 100);
        tool(robot, "select");
        dragAt(robot, 100, 100, 100, 300);
        assertThat(editor.document().node("p1").orElseThrow().y()).isEqualTo(300);

        robot.clickOn("#undo");
        assertThat(editor.document().node("p1").orElseThrow().y()).isEqualTo(100);
        robot.clickOn("#undo");
        assertThat(editor.document().places()).hasSize(1);
        robot.clickOn("#redo");
        robot.clickOn("#redo");
        assertThat(editor.document().places()).hasSize(2);
        assertThat(editor.document().node("p1").orElseThrow().y()).isEqualTo(300);

        clickAt(robot, 200, 100);
        robot.push(KeyCode.DELETE);
        assertThat(editor.document().places()).hasSize(1);
        robot.push(KeyCode.SHORTCUT, KeyCode.Z);
        assertThat(editor.document().places()).hasSize(2);
    }

    @Test
    void modeSwitcherShowsEveryMode(FxRobot robot) {
        robot.clickOn("#mode-monitor");
        assertThat(robot.lookup("#monitor").tryQuery()).isPresent();
        robot.clickOn("#mode-play-logger");
        assertThat(robot.lookup("#play-logger").tryQuery()).isPresent();
        robot.clickOn("#mode-editor");
        assertThat(robot.lookup("#editor").tryQuery()).isPresent();
    }
}
