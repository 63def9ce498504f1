package org.robograph.ide.editor;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Executor;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import javafx.collections.SetChangeListener;
import org.robograph.ide.canvas.AutoLayout;
import org.robograph.ide.canvas.NetRenderer;
import org.robograph.ide.canvas.RenderOverlay;
import org.robograph.ide.canvas.Shapes;
import org.robograph.ide.canvas.SvgSurface;
import org.robograph.ide.canvas.Viewport;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.ide.editor.document.UndoStack;
import org.robograph.ide.editor.analysis.AnalysisProblem;
import org.robograph.ide.editor.analysis.AnalysisViewModel;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Position;
import org.robograph.nets.xml.NetReader;
import org.robograph.nets.xml.NetWriter;

/**
 * The editor as a whole: the open document and its undo stack, files (new, open, save, save as,
 * recent, the unsaved-changes guard), exports, and the view models of its panels.
 */
public final class EditorViewModel {
    private final MessageCatalog catalog;
    private final NetLibrary library;
    private final EditorPrompts prompts;
    private final RecentFiles recentFiles;
    private final ObjectProperty<UndoStack> stack = new SimpleObjectProperty<>();
    private final ObjectProperty<Path> file = new SimpleObjectProperty<>();
    private final BooleanProperty dirty = new SimpleBooleanProperty();
    private final BooleanProperty canUndo = new SimpleBooleanProperty();
    private final BooleanProperty canRedo = new SimpleBooleanProperty();
    private final StringProperty undoText = new SimpleStringProperty("Undo");
    private final StringProperty redoText = new SimpleStringProperty("Redo");
    private final StringProperty title = new SimpleStringProperty();
    private final ObservableList<Path> recent = FXCollections.observableArrayList();
    private final NetCanvasViewModel canvas = new NetCanvasViewModel();
    private final PropertiesViewModel properties;
    private final NetPropertiesViewModel netProperties;
    private final ProblemsViewModel problems;
    private final AnalysisViewModel analysis;
    private final StringProperty saveCheck = new SimpleStringProperty("");

    /** Analyses run on the calling thread (tests, tools); the application passes executors. */
    public EditorViewModel(MessageCatalog catalog, NetLibrary library, EditorPrompts prompts, RecentFiles recentFiles) {
        this(catalog, library, prompts, recentFiles, Runnable::run, Runnable::run);
    }

    /**
     * @param background runs analyses (Analyze and after each save)
     * @param ui         applies their results: the FX thread
     */
    public EditorViewModel(MessageCatalog catalog, NetLibrary library, EditorPrompts prompts, RecentFiles recentFiles,
                           Executor background, Executor ui) {
        this.catalog = catalog;
        catalog.onChange(() -> ui.execute(this::refreshAfterCatalog));
        this.library = library;
        this.prompts = prompts;
        this.recentFiles = recentFiles;
        this.properties = new PropertiesViewModel(stack::get, catalog, library);
        this.netProperties = new NetPropertiesViewModel(stack::get);
        this.problems = new ProblemsViewModel(canvas::select);
        this.analysis = new AnalysisViewModel(() -> stack.get().document().toNet(), canvas, library::find,
                background, ui);
        canvas.stackProperty().bind(stack);
        properties.onRenamed(canvas::select);
        canvas.selection().addListener((SetChangeListener<ElementKey>) c -> properties.show(canvas.selection()));
        recent.setAll(recentFiles.list());
        setDocument(new NetDocument("NEW_NET"), null);
    }

    private void setDocument(NetDocument doc, Path path) {
        UndoStack s = new UndoStack(doc);
        s.addListener(this::stackChanged);
        analysis.reset();
        problems.setAnalysisWarnings(List.of());
        saveCheck.set("");
        file.set(path);
        stack.set(s);
        stackChanged();
    }

    private void stackChanged() {
        UndoStack s = stack.get();
        dirty.set(s.isDirty());
        canUndo.set(s.canUndo());
        canRedo.set(s.canRedo());
        undoText.set(s.undoDescription().map(d -> "Undo " + d).orElse("Undo"));
        redoText.set(s.redoDescription().map(d -> "Redo " + d).orElse("Redo"));
        String name = file.get() == null ? s.document().header().name() : file.get().getFileName().toString();
        title.set((s.isDirty() ? "* " : "") + name + " - RoboGraph");
        canvas.setProblemElements(problems.refresh(s.document(), catalog));
        properties.reload();
        netProperties.reload();
        analysis.documentChanged();
    }

    /** The catalog grew (the broker's live one arrived): problems and forms see its types. */
    private void refreshAfterCatalog() {
        canvas.setProblemElements(problems.refresh(stack.get().document(), catalog));
        properties.reload();
    }

    // ---------------- files ----------------

    /** Asks about unsaved changes; true when it is fine to throw the document away. */
    public boolean confirmDiscard() {
        if (!stack.get().isDirty()) {
            return true;
        }
        return switch (prompts.unsavedChanges(stack.get().document().header().name())) {
            case SAVE -> save();
            case DISCARD -> true;
            case CANCEL -> false;
        };
    }

    public boolean newNet() {
        if (!confirmDiscard()) {
            return false;
        }
        setDocument(new NetDocument("NEW_NET"), null);
        return true;
    }

    public boolean open() {
        if (!confirmDiscard()) {
            return false;
        }
        Optional<Path> p = prompts.chooseFileToOpen();
        return p.isPresent() && load(p.get());
    }

    /** Opens {@code path} (after the unsaved-changes guard). */
    public boolean open(Path path) {
        return confirmDiscard() && load(path);
    }

    private boolean load(Path path) {
        PetriNet net;
        try {
            net = NetReader.read(path);
        } catch (RuntimeException e) {
            prompts.showError("Cannot open " + path.getFileName(), String.valueOf(e.getMessage()));
            return false;
        }
        setDocument(layoutIfNeeded(NetDocument.fromNet(net)), path);
        remember(path);
        return true;
    }

    /** Opens a net (e.g. from the library) as a new, unsaved document. */
    public void openNet(PetriNet net) {
        setDocument(layoutIfNeeded(NetDocument.fromNet(net)), null);
    }

    /** Nets without positions (imported, generated) get a layered layout for the nodes that lack one. */
    static NetDocument layoutIfNeeded(NetDocument doc) {
        if (!doc.hasUnpositionedNodes()) {
            return doc;
        }
        Map<String, Position> layout = AutoLayout.layout(doc);
        double shift = 0;
        for (PlaceNode p : doc.places()) {
            if (!Double.isNaN(p.x())) {
                shift = Math.max(shift, p.x() + 2 * AutoLayout.COLUMN_GAP);
            }
        }
        for (NetNode t : doc.transitions()) {
            if (!Double.isNaN(t.x())) {
                shift = Math.max(shift, t.x() + 2 * AutoLayout.COLUMN_GAP);
            }
        }
        List<NetNode> all = new ArrayList<>(doc.places());
        all.addAll(doc.transitions());
        for (NetNode n : all) {
            if (Double.isNaN(n.x()) || Double.isNaN(n.y())) {
                Position p = layout.get(n.id());
                doc.previewMove(n.id(), p.x() + shift, p.y());
            }
        }
        return doc;
    }

    public boolean save() {
        if (file.get() == null) {
            return saveAs();
        }
        return write(file.get());
    }

    public boolean saveAs() {
        Optional<Path> p = prompts.chooseFileToSave(stack.get().document().header().name().toLowerCase() + ".net.xml");
        return p.isPresent() && saveAs(p.get());
    }

    public boolean saveAs(Path path) {
        if (!write(path)) {
            return false;
        }
        file.set(path);
        remember(path);
        stackChanged();
        return true;
    }

    private boolean write(Path path) {
        try {
            Files.writeString(path, NetWriter.write(stack.get().document().toNet()), StandardCharsets.UTF_8);
        } catch (IOException | RuntimeException e) {
            prompts.showError("Cannot save " + path.getFileName(), String.valueOf(e.getMessage()));
            return false;
        }
        stack.get().markSaved();
        checkAfterSave(path);
        return true;
    }

    /**
     * Validation on save: a bounded analysis of what was written. Its problems (and an incomplete
     * exploration) are listed as warnings in the problems panel, everything (races too) in the Analysis
     * panel; the save itself is never held up or refused.
     */
    private void checkAfterSave(Path path) {
        saveCheck.set("Saved " + path.getFileName() + "; analysing...");
        analysis.analyze(AnalysisViewModel.SAVE_LIMITS, rows -> {
            List<ProblemRow> warnings = new ArrayList<>();
            for (AnalysisProblem p : rows) {
                if (p.severity() != AnalysisProblem.Severity.PROBLEM && p.kind() != AnalysisProblem.Kind.INCOMPLETE) {
                    continue; // races are listed in the Analysis panel; an unanalysable net is in the validation rows
                }
                warnings.add(new ProblemRow(p.elements().stream().findFirst(), "analysis at save: " + p.title(),
                        ProblemRow.Severity.WARNING));
            }
            problems.setAnalysisWarnings(warnings);
            saveCheck.set("Saved " + path.getFileName() + "; " + (warnings.isEmpty() ? "the analysis found no problem"
                    : "the analysis warns: " + warnings.size() + (warnings.size() == 1 ? " item" : " items")
                    + " (see Problems and Analysis)"));
        });
    }

    private void remember(Path path) {
        try {
            recent.setAll(recentFiles.add(path));
        } catch (RuntimeException e) {
            recent.setAll(List.of(path));
        }
    }

    // ---------------- edit ----------------

    public void undo() {
        stack.get().undo();
    }

    public void redo() {
        stack.get().redo();
    }

    /** The whole net as SVG, drawn by the same renderer as the canvas, fitted with a margin. */
    public String exportSvg() {
        NetDocument doc = stack.get().document();
        double minX = 0;
        double minY = 0;
        double maxX = 200;
        double maxY = 100;
        boolean first = true;
        List<NetNode> all = new ArrayList<>(doc.places());
        all.addAll(doc.transitions());
        for (NetNode n : all) {
            double lx = n.x() - Shapes.halfWidth(n);
            double ly = n.y() - Shapes.halfHeight(n);
            double hx = n.x() + Shapes.halfWidth(n) + 200;
            double hy = n.y() + Shapes.halfHeight(n) + 40;
            minX = first ? lx : Math.min(minX, lx);
            minY = first ? ly : Math.min(minY, ly);
            maxX = first ? hx : Math.max(maxX, hx);
            maxY = first ? hy : Math.max(maxY, hy);
            first = false;
        }
        double margin = 20;
        Viewport vp = new Viewport();
        vp.set(1, margin - minX, margin - minY);
        RenderOverlay overlay = new RenderOverlay();
        overlay.showGrid = false;
        SvgSurface svg = new SvgSurface();
        new NetRenderer().draw(doc, vp, maxX - minX + 2 * margin, maxY - minY + 2 * margin, overlay, svg);
        return svg.document();
    }

    public void exportSvg(Path path) throws IOException {
        Files.writeString(path, exportSvg(), StandardCharsets.UTF_8);
    }

    // ---------------- accessors ----------------

    public NetCanvasViewModel canvas() {
        return canvas;
    }

    public PropertiesViewModel properties() {
        return properties;
    }

    public NetPropertiesViewModel netProperties() {
        return netProperties;
    }

    public ProblemsViewModel problems() {
        return problems;
    }

    public AnalysisViewModel analysis() {
        return analysis;
    }

    /** What the analysis after the last save said, for the status bar. */
    public StringProperty saveCheckProperty() {
        return saveCheck;
    }

    public MessageCatalog catalog() {
        return catalog;
    }

    public NetLibrary library() {
        return library;
    }

    public EditorPrompts prompts() {
        return prompts;
    }

    public ObjectProperty<UndoStack> stackProperty() {
        return stack;
    }

    public NetDocument document() {
        return stack.get().document();
    }

    public ObjectProperty<Path> fileProperty() {
        return file;
    }

    public BooleanProperty dirtyProperty() {
        return dirty;
    }

    public BooleanProperty canUndoProperty() {
        return canUndo;
    }

    public BooleanProperty canRedoProperty() {
        return canRedo;
    }

    public StringProperty undoTextProperty() {
        return undoText;
    }

    public StringProperty redoTextProperty() {
        return redoText;
    }

    public StringProperty titleProperty() {
        return title;
    }

    public ObservableList<Path> recent() {
        return recent;
    }

    /** Library nets by name, for the "open from library" menu. */
    public Map<String, PetriNet> libraryNets() {
        Map<String, PetriNet> m = new LinkedHashMap<>();
        library.names().forEach(n -> library.find(n).ifPresent(net -> m.put(n, net)));
        return m;
    }
}
