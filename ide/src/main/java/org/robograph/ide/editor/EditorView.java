package org.robograph.ide.editor;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import javafx.collections.ListChangeListener;
import javafx.scene.control.Button;
import javafx.scene.control.CheckMenuItem;
import javafx.scene.control.Label;
import javafx.scene.control.Menu;
import javafx.scene.control.MenuBar;
import javafx.scene.control.MenuItem;
import javafx.scene.control.SeparatorMenuItem;
import javafx.scene.control.SplitPane;
import javafx.scene.control.Tab;
import javafx.scene.control.TextInputControl;
import javafx.scene.control.TabPane;
import javafx.scene.control.ToggleButton;
import javafx.scene.control.ToggleGroup;
import javafx.scene.control.ToolBar;
import javafx.scene.image.PixelFormat;
import javafx.scene.image.WritableImage;
import javafx.scene.input.KeyCode;
import javafx.scene.input.KeyCombination;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.VBox;
import org.robograph.ide.canvas.PngEncoder;
import org.robograph.ide.editor.analysis.AnalysisView;

/** The editor mode: menus, tool palette, canvas, property panels and the problems list. */
public final class EditorView extends BorderPane {
    private final EditorViewModel vm;
    private final NetCanvasView canvasView;
    private final Optional<DialogPrompts> dialogs;
    private TabPane side;

    public EditorView(EditorViewModel vm) {
        this.vm = vm;
        this.dialogs = vm.prompts() instanceof DialogPrompts d ? Optional.of(d) : Optional.empty();
        setId("editor");
        canvasView = new NetCanvasView(vm.canvas());
        side = new TabPane(new Tab("Element", new PropertiesView(vm.properties())),
                new Tab("Net", new NetPropertiesView(vm.netProperties())),
                new Tab("Analysis", new AnalysisView(vm.analysis())));
        side.setId("side-tabs");
        // an offline run (or a chosen witness) plays on the canvas: its player is in the Analysis tab
        vm.analysis().player().playingProperty().addListener((o, was, now) -> {
            if (now) {
                side.getSelectionModel().select(2);
            }
        });
        side.getTabs().forEach(t -> t.setClosable(false));
        side.setPrefWidth(340);
        vm.canvas().selection().addListener((javafx.collections.SetChangeListener<
                org.robograph.ide.editor.document.ElementKey>) c -> {
            if (!vm.canvas().selection().isEmpty()) {
                side.getSelectionModel().select(0);
            }
        });
        SplitPane split = new SplitPane(canvasView, side);
        split.setDividerPositions(0.7);
        SplitPane.setResizableWithParent(side, false);
        Label status = new Label();
        status.setId("status");
        status.textProperty().bind(vm.canvas().statusProperty());
        Label saveCheck = new Label();
        saveCheck.setId("save-check");
        saveCheck.textProperty().bind(vm.saveCheckProperty());
        javafx.scene.layout.Region gap = new javafx.scene.layout.Region();
        javafx.scene.layout.HBox.setHgrow(gap, javafx.scene.layout.Priority.ALWAYS);
        javafx.scene.layout.HBox statusBar = new javafx.scene.layout.HBox(status, gap, saveCheck);
        ProblemsView problems = new ProblemsView(vm.problems(), () -> {
            var sel = vm.canvas().selection();
            if (!sel.isEmpty()) {
                vm.canvas().centreOn(sel.iterator().next(), canvasView.getWidth(), canvasView.getHeight());
            }
        }, () -> side.getSelectionModel().select(1));
        setTop(new VBox(menus(), tools()));
        setCenter(split);
        setBottom(new VBox(problems, statusBar));
        canvasView.setOnKeyPressed(e -> {
            if (e.getCode() == KeyCode.DELETE || e.getCode() == KeyCode.BACK_SPACE) {
                vm.canvas().deleteSelection();
                e.consume();
            } else if (e.getCode() == KeyCode.ESCAPE) {
                vm.canvas().selection().clear();
                vm.canvas().toolProperty().set(Tool.SELECT);
            }
        });
        vm.stackProperty().addListener((o, a, b) -> javafx.application.Platform.runLater(this::fitLater));
    }

    private void fitLater() {
        vm.canvas().fit(canvasView.getWidth(), canvasView.getHeight());
    }

    public NetCanvasView canvasView() {
        return canvasView;
    }

    private MenuBar menus() {
        Menu file = new Menu("File");
        file.setId("menu-file");
        Menu recent = new Menu("Open recent");
        recent.setId("menu-recent");
        Runnable fillRecent = () -> recent.getItems().setAll(vm.recent().stream().map(p -> {
            MenuItem i = new MenuItem(p.toString());
            i.setOnAction(e -> vm.open(p));
            return i;
        }).toList());
        fillRecent.run();
        vm.recent().addListener((ListChangeListener<Path>) c -> fillRecent.run());
        Menu library = new Menu("Open from library");
        vm.libraryNets().forEach((name, net) -> {
            MenuItem i = new MenuItem(name);
            i.setOnAction(e -> {
                if (vm.confirmDiscard()) {
                    vm.openNet(net);
                }
            });
            library.getItems().add(i);
        });
        file.getItems().addAll(
                item("New", "file-new", "Shortcut+N", vm::newNet),
                item("Open...", "file-open", "Shortcut+O", vm::open),
                recent, library,
                new SeparatorMenuItem(),
                item("Save", "file-save", "Shortcut+S", vm::save),
                item("Save as...", "file-save-as", "Shortcut+Shift+S", vm::saveAs),
                new SeparatorMenuItem(),
                item("Export PNG...", "file-export-png", null, this::exportPng),
                item("Export SVG...", "file-export-svg", null, this::exportSvg));
        Menu edit = new Menu("Edit");
        MenuItem undo = item("Undo", "edit-undo", "Shortcut+Z", vm::undo);
        undo.textProperty().bind(vm.undoTextProperty());
        undo.disableProperty().bind(vm.canUndoProperty().not());
        MenuItem redo = item("Redo", "edit-redo", "Shortcut+Y", vm::redo);
        redo.textProperty().bind(vm.redoTextProperty());
        redo.disableProperty().bind(vm.canRedoProperty().not());
        edit.getItems().addAll(undo, redo, new SeparatorMenuItem(),
                item("Copy", "edit-copy", "Shortcut+C", canvasOrText(() -> vm.canvas().copy(), TextInputControl::copy)),
                item("Paste", "edit-paste", "Shortcut+V", canvasOrText(() -> vm.canvas().paste(),
                        TextInputControl::paste)),
                item("Delete", "edit-delete", null, () -> vm.canvas().deleteSelection()),
                item("Select all", "edit-select-all", "Shortcut+A", canvasOrText(() -> vm.canvas().selectAll(),
                        TextInputControl::selectAll)));
        Menu view = new Menu("View");
        CheckMenuItem snap = new CheckMenuItem("Snap to grid");
        snap.selectedProperty().bindBidirectional(vm.canvas().snapToGridProperty());
        view.getItems().addAll(
                item("Fit to window", "view-fit", "Shortcut+0", this::fitLater),
                item("Auto-layout", "view-layout", "Shortcut+L",
                        () -> vm.canvas().autoLayout(canvasView.getWidth(), canvasView.getHeight())),
                snap);
        Menu analysis = new Menu("Analysis");
        analysis.setId("menu-analysis");
        analysis.getItems().add(item("Analyze", "analysis-analyze", "F5", this::analyze));
        MenuBar bar = new MenuBar(file, edit, view, analysis);
        bar.setId("editor-menus");
        return bar;
    }

    /** Edit commands act on the text field being typed in, if any, else on the canvas. */
    private Runnable canvasOrText(Runnable canvasAction, java.util.function.Consumer<TextInputControl> textAction) {
        return () -> {
            javafx.scene.Node focus = getScene() == null ? null : getScene().getFocusOwner();
            if (focus instanceof javafx.scene.control.ComboBox<?> c && c.isEditable()) {
                focus = c.getEditor();
            }
            if (focus instanceof TextInputControl t) {
                textAction.accept(t);
            } else {
                canvasAction.run();
            }
        };
    }

    private static MenuItem item(String text, String id, String accel, Runnable action) {
        MenuItem i = new MenuItem(text);
        i.setId(id);
        if (accel != null) {
            i.setAccelerator(KeyCombination.keyCombination(accel));
        }
        i.setOnAction(e -> action.run());
        return i;
    }

    private ToolBar tools() {
        ToggleGroup group = new ToggleGroup();
        ToolBar bar = new ToolBar();
        bar.setId("palette");
        for (Tool t : Tool.values()) {
            ToggleButton b = new ToggleButton(t.label());
            b.setId("tool-" + t.name().toLowerCase().replace('_', '-'));
            b.setToggleGroup(group);
            b.setUserData(t);
            b.setSelected(vm.canvas().toolProperty().get() == t);
            b.setOnAction(e -> vm.canvas().toolProperty().set(t));
            vm.canvas().toolProperty().addListener((o, a, now) -> b.setSelected(now == t));
            bar.getItems().add(b);
        }
        Button undo = new Button("Undo");
        undo.setId("undo");
        undo.disableProperty().bind(vm.canUndoProperty().not());
        undo.setOnAction(e -> vm.undo());
        Button redo = new Button("Redo");
        redo.setId("redo");
        redo.disableProperty().bind(vm.canRedoProperty().not());
        redo.setOnAction(e -> vm.redo());
        Button analyze = new Button("Analyze");
        analyze.setId("analyze");
        analyze.disableProperty().bind(vm.analysis().runningProperty());
        analyze.setOnAction(e -> analyze());
        bar.getItems().addAll(new javafx.scene.control.Separator(), undo, redo,
                new javafx.scene.control.Separator(), analyze);
        return bar;
    }

    /** The Analyze command: shows the Analysis panel and runs the bounded analysis. */
    private void analyze() {
        side.getSelectionModel().select(2);
        vm.analysis().analyze();
    }

    /** The canvas as it is on screen, as PNG bytes. */
    public byte[] snapshotPng() {
        WritableImage img = canvasView.canvas().snapshot(null, null);
        int w = (int) img.getWidth();
        int h = (int) img.getHeight();
        int[] argb = new int[w * h];
        img.getPixelReader().getPixels(0, 0, w, h, PixelFormat.getIntArgbInstance(), argb, 0, w);
        return PngEncoder.encode(argb, w, h);
    }

    private void exportPng() {
        dialogs.flatMap(d -> d.chooseExport("PNG image", "png", vm.document().header().name())).ifPresent(p -> {
            try {
                Files.write(p, snapshotPng());
            } catch (IOException e) {
                vm.prompts().showError("Cannot export", e.getMessage());
            }
        });
    }

    private void exportSvg() {
        dialogs.flatMap(d -> d.chooseExport("SVG drawing", "svg", vm.document().header().name())).ifPresent(p -> {
            try {
                vm.exportSvg(p);
            } catch (IOException e) {
                vm.prompts().showError("Cannot export", e.getMessage());
            }
        });
    }
}
