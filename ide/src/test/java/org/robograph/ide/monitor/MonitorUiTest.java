package org.robograph.ide.monitor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.concurrent.TimeUnit;
import javafx.application.Platform;
import javafx.scene.Scene;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.TabPane;
import javafx.scene.control.TextArea;
import javafx.stage.Stage;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.robograph.ide.app.MainView;
import org.robograph.ide.app.MainViewModel;
import org.robograph.ide.app.Mode;
import org.robograph.ide.app.StartOptions;
import org.robograph.ide.editor.EditorViewModel;
import org.robograph.ide.editor.MessageCatalog;
import org.robograph.ide.editor.RecentFiles;
import org.robograph.jipc.client.Publication;
import org.robograph.nets.library.NetLibrary;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;
import org.testfx.util.WaitForAsyncUtils;

/**
 * The Monitor mode as {@code --monitor HOST:PORT} opens it, following {@code r1/dispatch} over a real
 * broker in this JVM: connect, GO_POINT's tab and live marking, "why isn't it firing?" naming the false
 * guard part, the inspector, and an operator's cancel.
 */
@Tag("ui")
@Tag("socket")
@ExtendWith(ApplicationExtension.class)
class MonitorUiTest {
    private static BrokerRig rig;
    private static final java.util.concurrent.atomic.AtomicInteger SESSIONS = new java.util.concurrent.atomic.AtomicInteger();
    MainViewModel main;
    BrokerSettingsStore settings;

    @BeforeAll
    static void startBrokerAndDispatcher() throws Exception {
        rig = BrokerRig.open(Files.createTempDirectory("rg-monitor").resolve("r1.log.xml"));
    }

    @AfterAll
    static void stop() throws Exception {
        rig.close();
    }

    @Start
    void start(Stage stage) throws Exception {
        Path dir = Files.createTempDirectory("rg-monitor-ui");
        EditorViewModel editor = new EditorViewModel(MessageCatalog.builtIn(), NetLibrary.builtIn(),
                new NoPrompts(), new RecentFiles(dir.resolve("r.txt")));
        main = new MainViewModel(editor, new StartOptions(Optional.empty(), Optional.of("127.0.0.1:" + rig.port()), List.of(),
                Optional.empty()), Platform::runLater, settings = BrokerSettingsStore.inMemory());
        main.monitor().settings().nameProperty().set("ide/ui-test-" + SESSIONS.incrementAndGet());
        stage.setScene(new Scene(new MainView(main), 1200, 760));
        stage.setOnHidden(e -> main.monitor().close());
        stage.show();
    }

    /** The editor is not used here. */
    private static final class NoPrompts implements org.robograph.ide.editor.EditorPrompts {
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

    private static javafx.scene.control.Tab tab(TabPane tabs, String id) {
        return tabs.getTabs().stream().filter(t -> ("monitor-tab-" + id).equals(t.getId())).findFirst().orElseThrow();
    }

    /** The state line of instance {@code id}'s tab (read on the FX thread). */
    private static String info(TabPane tabs, String id) {
        return tab(tabs, id).getContent().lookup(".label") instanceof Label l ? l.getText() : "";
    }

    private static <T> T fx(Callable<T> read) throws Exception {
        return WaitForAsyncUtils.asyncFx(read).get(5, TimeUnit.SECONDS);
    }

    /** Waits (with a deadline generous for a loaded 2-core box) and names what the monitor showed if in vain. */
    private void until(String what, Callable<Boolean> condition) throws Exception {
        try {
            WaitForAsyncUtils.waitFor(45, TimeUnit.SECONDS, () -> fx(condition));
        } catch (java.util.concurrent.TimeoutException e) {
            String shown = fx(() -> main.monitor().instances().toString() + " / " + main.monitor().statusProperty().get());
            throw new AssertionError("timed out waiting for " + what + "; the monitor had: " + shown, e);
        }
    }

    @Test
    void followsADispatcherExplainsAGuardAndCancelsATask(FxRobot robot) throws Exception {
        assertThat(main.modeProperty().get()).isEqualTo(Mode.MONITOR);
        robot.clickOn("#monitor-connect");
        until("the dispatcher from the catalog", () -> main.monitor().dispatchers().contains("r1/dispatch"));

        rig.module.publish(Publication.to("r1/dispatch", "Run_Petri_Net",
                Map.of("net", "GO_POINT", "id", "g", "args", Map.of("x", 1, "y", 2))));
        TabPane tabs = robot.lookup("#monitor-tabs").queryAs(TabPane.class);
        until("g's tab", () -> tabs.getTabs().stream().anyMatch(t -> "monitor-tab-g".equals(t.getId())));
        rig.module.publish("navigator_plan", Map.of("ok", true));
        until("g in go", () -> info(tabs, "g").contains("marking: [go]") && info(tabs, "g").contains("fired: path"));

        @SuppressWarnings("unchecked")
        ComboBox<String> transition = robot.lookup("#monitor-why-transition").queryAs(ComboBox.class);
        robot.interact(() -> tabs.getSelectionModel().select(tab(tabs, "g")));
        until("g's transitions", () -> transition.getItems().contains("no_path"));
        robot.interact(() -> transition.setValue("no_path"));
        TextArea why = robot.lookup("#monitor-why").queryAs(TextArea.class);
        until("the guard explained", () -> why.getText().contains("!msg.ok  ->  false"));
        String explained = fx(why::getText);
        assertThat(explained).contains("Input places without a mark: set_goal").contains("Guard: !msg.ok (false now)");
        InspectorTable inspector = robot.lookup("#monitor-inspector").queryAs(InspectorTable.class);
        assertThat(fx(() -> List.copyOf(inspector.getItems()))).singleElement().satisfies(m -> {
            assertThat(m.type()).isEqualTo("navigator_plan");
            assertThat(m.from()).isEqualTo("r1/nav");
            assertThat(m.fields()).containsEntry("ok", true);
        });

        robot.clickOn("#monitor-cancel-priority").write("5");
        robot.clickOn("#monitor-cancel");
        Label result = robot.lookup("#monitor-action-result").queryAs(Label.class);
        until("the cancel's outcome", () -> result.getText().contains("'g' ended: cancelled"));
        until("g's tab shows the end", () -> info(tabs, "g").contains("ended:cancelled"));
    }

    @Test
    void theEditorsRunStartsTheOpenNetAndTheMonitorShowsIt(FxRobot robot) throws Exception {
        assertThat(robot.lookup("#monitor-address").queryAs(javafx.scene.control.TextField.class).getText())
                .isEqualTo("127.0.0.1:" + rig.port());
        robot.clickOn("#monitor-connect");
        until("the dispatcher from the catalog", () -> main.monitor().dispatchers().contains("r1/dispatch"));
        assertThat(settings.load()).get().extracting(BrokerSettings::address).isEqualTo("127.0.0.1:" + rig.port());

        robot.clickOn("#mode-editor");
        robot.interact(() -> main.editor().openNet(NetLibrary.builtIn().find("GO_POINT").orElseThrow()));
        @SuppressWarnings("unchecked")
        ComboBox<String> dispatcher = robot.lookup("#run-dispatcher").queryAs(ComboBox.class);
        robot.interact(() -> dispatcher.setValue("r1/dispatch"));
        robot.clickOn("#run-args");
        assertThat(fx(() -> robot.lookup("#run-args").queryAs(javafx.scene.control.TextField.class).getText()))
                .isEqualTo("x=, y=, timeout=");
        robot.interact(() -> robot.lookup("#run-args").queryAs(javafx.scene.control.TextField.class).setText("x=3, y=4"));
        robot.clickOn("#run-on-dispatcher");
        until("the monitor after Run", () -> main.modeProperty().get() == Mode.MONITOR);
        TabPane tabs = robot.lookup("#monitor-tabs").queryAs(TabPane.class);
        until("the run task's tab", () -> tabs.getTabs().stream().anyMatch(t -> t.getText().contains("(GO_POINT)")
                && t.getText().contains("ide-ui-test-")));
        assertThat(fx(() -> robot.lookup("#run-status").queryAs(Label.class).getText())).contains("Accepted by r1/dispatch");

        // the operator's Start: the dispatcher is preselected, the net and the arguments typed
        @SuppressWarnings("unchecked")
        ComboBox<String> net = robot.lookup("#monitor-start-net").queryAs(ComboBox.class);
        robot.interact(() -> net.getEditor().setText("GO_POINT"));
        robot.clickOn("#monitor-start-id").write("op2");
        robot.clickOn("#monitor-start-args").write("x=5, y=6");
        robot.clickOn("#monitor-start");
        Label result = robot.lookup("#monitor-action-result").queryAs(Label.class);
        until("the start's outcome", () -> result.getText().contains("Accepted by r1/dispatch: 'op2'"));
        until("op2's tab", () -> tabs.getTabs().stream().anyMatch(t -> "monitor-tab-op2".equals(t.getId())));
        assertThat(fx(() -> main.monitor().instance("r1/dispatch", "op2").orElseThrow().params()))
                .containsEntry("x", 5).containsEntry("y", 6);
    }
}
