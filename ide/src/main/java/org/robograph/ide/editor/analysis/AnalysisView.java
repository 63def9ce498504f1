package org.robograph.ide.editor.analysis;

import javafx.animation.Animation;
import javafx.animation.KeyFrame;
import javafx.animation.Timeline;
import javafx.scene.control.Button;
import javafx.scene.control.Label;
import javafx.scene.control.ListView;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;
import javafx.scene.layout.VBox;
import javafx.util.Duration;

/** The Analysis panel: the Analyze button, what was found, and the player of the selected problem's sequence. */
public final class AnalysisView extends VBox {
    /** Time between two steps when playing. */
    public static final Duration STEP = Duration.millis(700);

    public AnalysisView(AnalysisViewModel vm) {
        super(6);
        setId("analysis");
        setStyle("-fx-padding: 6;");
        Button analyze = new Button("Analyze");
        analyze.setId("analysis-run");
        analyze.setOnAction(e -> vm.analyze());
        analyze.disableProperty().bind(vm.runningProperty());
        analyze.setMinWidth(javafx.scene.layout.Region.USE_PREF_SIZE);
        Button stop = new Button("Stop");
        stop.setId("analysis-stop");
        stop.setOnAction(e -> vm.stop());
        stop.disableProperty().bind(vm.runningProperty().not());
        stop.setMinWidth(javafx.scene.layout.Region.USE_PREF_SIZE);
        Label summary = label("analysis-summary");
        summary.textProperty().bind(vm.summaryProperty());
        Label abstraction = label("analysis-abstraction");
        abstraction.textProperty().bind(vm.abstractionProperty());
        abstraction.setStyle("-fx-text-fill: #6b7280; -fx-font-size: 11;");

        ListView<AnalysisProblem> list = new ListView<>(vm.problems());
        list.setId("analysis-problems");
        list.setPlaceholder(new Label("Nothing listed."));
        list.setCellFactory(v -> new javafx.scene.control.ListCell<>() {
            @Override
            protected void updateItem(AnalysisProblem item, boolean empty) {
                super.updateItem(item, empty);
                setText(empty || item == null ? null : item.toString());
                setWrapText(true);
                setPrefWidth(0);
            }
        });
        VBox.setVgrow(list, Priority.ALWAYS);
        list.getSelectionModel().selectedItemProperty().addListener((o, a, p) -> vm.select(p));
        vm.selectedProperty().addListener((o, a, p) -> {
            if (p == null) {
                list.getSelectionModel().clearSelection();
            } else if (list.getSelectionModel().getSelectedItem() != p) {
                list.getSelectionModel().select(p);
            }
        });

        FiringPlayerViewModel player = vm.player();
        Button first = button("|\u25C0", "First: the initial marking", "player-first", player::first);
        Button back = button("\u25C0", "Back one firing", "player-back", player::back);
        Button play = button("\u25B6 Play", "Play the sequence", "player-play", player::play);
        Button pause = button("|| Pause", "Pause", "player-pause", player::pause);
        Button forward = button("\u25B6", "Forward one firing", "player-forward", player::forward);
        Button last = button("\u25B6|", "Last: the marking the sequence reaches", "player-last", player::last);
        for (Button b : new Button[] {first, back, play, forward, last}) {
            b.disableProperty().bind(player.loadedProperty().not());
        }
        play.visibleProperty().bind(player.playingProperty().not());
        play.managedProperty().bind(play.visibleProperty());
        pause.visibleProperty().bind(player.playingProperty());
        pause.managedProperty().bind(pause.visibleProperty());
        Label position = label("player-position");
        position.textProperty().bind(player.positionTextProperty());
        HBox controls = new HBox(4, first, back, play, pause, forward, last);
        controls.setId("player");

        Timeline timer = new Timeline(new KeyFrame(STEP, e -> player.tick()));
        timer.setCycleCount(Animation.INDEFINITE);
        player.playingProperty().addListener((o, a, now) -> {
            if (now) {
                timer.play();
            } else {
                timer.stop();
            }
        });
        getChildren().addAll(new javafx.scene.layout.HBox(6, analyze, stop), summary, abstraction, list, controls,
                position);
    }

    private static Label label(String id) {
        Label l = new Label();
        l.setId(id);
        l.setWrapText(true);
        l.setMinHeight(javafx.scene.layout.Region.USE_PREF_SIZE);
        return l;
    }

    private static Button button(String text, String tip, String id, Runnable action) {
        Button b = new Button(text);
        b.setTooltip(new javafx.scene.control.Tooltip(tip));
        b.setId(id);
        b.setOnAction(e -> action.run());
        return b;
    }
}
