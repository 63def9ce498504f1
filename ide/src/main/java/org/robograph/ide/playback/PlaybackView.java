package org.robograph.ide.playback;

import java.io.File;
import java.io.IOException;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;
import javafx.animation.AnimationTimer;
import javafx.collections.ObservableListBase;
import javafx.scene.control.Button;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.ListCell;
import javafx.scene.control.ListView;
import javafx.scene.control.Slider;
import javafx.scene.control.SplitPane;
import javafx.scene.control.Tab;
import javafx.scene.control.TabPane;
import javafx.scene.control.TextArea;
import javafx.scene.control.TextField;
import javafx.scene.control.ToolBar;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.HBox;
import javafx.scene.layout.Priority;
import javafx.scene.layout.VBox;
import javafx.stage.FileChooser;
import org.robograph.ide.canvas.MarkedNetPane;

/**
 * The Play-logger mode: a tab per instance (the net drawn from the log's XML with the marking at the
 * current event as an overlay), buttons, speed, a jump field, a timeline slider, the event list and the
 * selected event's details. Playing is an {@link AnimationTimer} calling {@link PlaybackViewModel#tick}.
 */
public final class PlaybackView extends BorderPane {
    private final PlaybackViewModel vm;
    private final TabPane tabs = new TabPane();
    private final Map<String, InstanceTab> byKey = new HashMap<>();
    private final ListView<Integer> events = new ListView<>();
    private final EventList eventItems = new EventList();
    private final TextArea details = new TextArea();
    private final Slider slider = new Slider(0, 1, 0);
    private final Label where = new Label();
    private final TimelineMarks marks;
    private boolean moving;

    public PlaybackView(PlaybackViewModel vm) {
        this.vm = vm;
        this.marks = new TimelineMarks(vm);
        setId("play-logger");
        Button open = new Button("Open logs...");
        open.setOnAction(e -> chooseLogs());
        Button first = button("|<", "play-first", "Before the first event", () -> vm.seek(0));
        Button back = button("<", "play-back", "Step back one event", vm::stepBackward);
        Button play = button(">>", "play-play", "Play / pause", () -> {
            if (vm.playingProperty().get()) {
                vm.pause();
            } else {
                vm.play();
            }
        });
        Button fwd = button(">", "play-forward", "Step forward one event", vm::stepForward);
        Button last = button(">|", "play-last", "After the last event", () -> vm.seek(vm.eventCount()));
        Button previousMark = button("<<|", "play-previous-marker", "Back to the previous start, end, refusal or log line",
                vm::previousMarker);
        Button nextMark = button("|>>", "play-next-marker", "On to the next start, end, refusal or log line",
                vm::nextMarker);
        ComboBox<Double> speed = new ComboBox<>();
        speed.setId("play-speed");
        speed.getItems().setAll(0.5, 1.0, 2.0, 5.0, 10.0, 100.0);
        speed.setValue(1.0);
        speed.valueProperty().addListener((o, a, v) -> vm.speedProperty().set(v == null ? 1 : v));
        TextField jump = new TextField();
        jump.setId("play-jump");
        jump.setPromptText("event # or 12.5s");
        jump.setPrefColumnCount(9);
        jump.setOnAction(e -> {
            String t = jump.getText().strip();
            try {
                if (t.endsWith("s")) {
                    vm.seekTime(Double.parseDouble(t.substring(0, t.length() - 1)));
                } else {
                    vm.seekEvent(Integer.parseInt(t));
                }
            } catch (NumberFormatException ex) {
                vm.statusProperty().set("Jump: '" + t + "' is neither an event number nor a time like 12.5s");
            }
        });
        ToolBar bar = new ToolBar(open, first, back, play, fwd, last, previousMark, nextMark, new Label("x"), speed,
                new Label("Jump:"), jump);
        setTop(bar);

        events.setId("play-events");
        events.setItems(eventItems);
        events.setCellFactory(l -> new ListCell<>() {
            @Override
            protected void updateItem(Integer item, boolean empty) {
                super.updateItem(item, empty);
                setText(empty || item == null ? null : vm.event(item).summary());
            }
        });
        events.getSelectionModel().selectedItemProperty().addListener((o, a, i) -> {
            if (i != null) {
                details.setText(vm.event(i).details());
                if (!moving) {
                    vm.seek(i + 1);
                }
            }
        });
        details.setId("play-details");
        details.setEditable(false);
        details.setWrapText(true);
        SplitPane right = new SplitPane(events, details);
        right.setOrientation(javafx.geometry.Orientation.VERTICAL);
        tabs.setId("play-tabs");
        SplitPane center = new SplitPane(tabs, right);
        center.setDividerPositions(0.65);
        setCenter(center);

        slider.setId("play-slider");
        slider.valueProperty().addListener((o, a, v) -> {
            if (!moving) {
                vm.seek((int) Math.round(v.doubleValue()));
            }
        });
        where.setId("play-position");
        Label status = new Label();
        status.setId("play-status");
        status.textProperty().bind(vm.statusProperty());
        // the markers strip spans the slider's track: the slider's width less its thumb's
        marks.widthProperty().bind(slider.widthProperty().subtract(14));
        marks.setTranslateX(7);
        VBox timeline = new VBox(0, slider, marks);
        HBox.setHgrow(timeline, Priority.ALWAYS);
        setBottom(new VBox(2, new HBox(8, timeline, where), status));

        vm.sizeProperty().addListener((o, a, n) -> reload());
        vm.positionProperty().addListener((o, a, p) -> follow());
        vm.instances().addListener((javafx.collections.ListChangeListener<InstanceState>) c -> refreshTabs());
        AnimationTimer timer = new AnimationTimer() {
            private long lastNanos = -1;

            @Override
            public void handle(long now) {
                if (lastNanos >= 0 && vm.playingProperty().get()) {
                    vm.tick((now - lastNanos) / 1e9);
                }
                lastNanos = now;
            }
        };
        timer.start();
        reload();
    }

    private static Button button(String text, String id, String tip, Runnable action) {
        Button b = new Button(text);
        b.setId(id);
        b.setTooltip(new javafx.scene.control.Tooltip(tip));
        b.setOnAction(e -> action.run());
        return b;
    }

    private void chooseLogs() {
        FileChooser fc = new FileChooser();
        fc.getExtensionFilters().add(new FileChooser.ExtensionFilter("Dispatcher logs", "*.log.xml"));
        List<File> files = fc.showOpenMultipleDialog(getScene() == null ? null : getScene().getWindow());
        if (files != null && !files.isEmpty()) {
            try {
                vm.open(files.stream().map(File::toPath).collect(Collectors.toList()));
            } catch (IOException | RuntimeException e) {
                vm.statusProperty().set("Cannot open: " + e.getMessage());
            }
        }
    }

    private void reload() {
        eventItems.changed();
        slider.setMax(Math.max(1, vm.eventCount()));
        marks.redraw();
        follow();
    }

    private void follow() {
        moving = true;
        try {
            int p = vm.positionProperty().get();
            slider.setValue(p);
            where.setText("Event " + p + " / " + vm.eventCount() + "   " + LogIndex.formatTime(vm.timeProperty().get()));
            if (p > 0) {
                events.getSelectionModel().select(p - 1);
                events.scrollTo(Math.max(0, p - 6));
            } else {
                events.getSelectionModel().clearSelection();
                details.clear();
            }
        } finally {
            moving = false;
        }
    }

    private void refreshTabs() {
        java.util.Set<String> present = new java.util.HashSet<>();
        for (InstanceState s : vm.instances()) {
            present.add(s.key());
            InstanceTab t = byKey.computeIfAbsent(s.key(), k -> {
                InstanceTab nt = new InstanceTab(s);
                tabs.getTabs().add(nt.tab);
                return nt;
            });
            t.show(s);
        }
        byKey.entrySet().removeIf(e -> {
            if (!present.contains(e.getKey())) {
                tabs.getTabs().remove(e.getValue().tab);
                return true;
            }
            return false;
        });
    }

    /** One instance's tab: its net with the marking overlay, state and variables above it. */
    private final class InstanceTab {
        final Tab tab = new Tab();
        final Label info = new Label();
        final MarkedNetPane net = new MarkedNetPane();

        InstanceTab(InstanceState s) {
            tab.setClosable(false);
            tab.setId("play-tab-" + s.id());
            vm.net(s.hash()).ifPresent(net::setNet);
            info.setWrapText(true);
            VBox.setVgrow(net, Priority.ALWAYS);
            tab.setContent(new VBox(4, info, net));
        }

        void show(InstanceState s) {
            tab.setText(s.dispatcher() + " " + s.id() + " (" + s.net() + ")");
            info.setText("State: " + s.state() + "   marking: " + s.marking() + s.lastFired().map(t -> "   fired: " + t)
                    .orElse("") + "   vars: " + s.vars());
            net.show(s.marking(), s.lastFired().orElse(""));
        }
    }

    /** The event numbers 0..n-1 without materialising them: cells ask the view model for the text. */
    private final class EventList extends ObservableListBase<Integer> {
        private int size;

        void changed() {
            int before = size;
            size = vm.eventCount();
            beginChange();
            if (before > 0) {
                nextRemove(0, java.util.Collections.nCopies(before, 0));
            }
            if (size > 0) {
                nextAdd(0, size);
            }
            endChange();
        }

        @Override
        public Integer get(int index) {
            return index;
        }

        @Override
        public int size() {
            return size;
        }
    }
}
