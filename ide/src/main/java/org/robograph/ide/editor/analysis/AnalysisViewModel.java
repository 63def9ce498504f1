package org.robograph.ide.editor.analysis;

import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.Executor;
import java.util.function.Consumer;
import java.util.function.Function;
import java.util.function.Supplier;
import java.util.stream.Collectors;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import org.robograph.ide.editor.NetCanvasViewModel;
import org.robograph.nets.analysis.AnalysisReport;
import org.robograph.nets.analysis.Analyzer;
import org.robograph.nets.analysis.Invariants;
import org.robograph.nets.analysis.Limits;
import org.robograph.nets.model.PetriNet;

/**
 * The Analyze command: runs {@link Analyzer#analyzeBinary} (the dispatcher's firing rule) on a snapshot of
 * the document off the UI thread, bounded, and lists what it found. Selecting a problem highlights its
 * elements on the canvas and loads its firing sequence into the {@link #player()}, whose markings are shown
 * as a canvas overlay; the document's own marks are never touched.
 *
 * <p>Threading: the analysis runs on {@code background}; its result is applied on {@code ui} (the FX
 * thread in the application, the calling thread in tests). A result for a net that has been edited
 * since is still shown but flagged {@link #staleProperty() stale}.
 */
public final class AnalysisViewModel {
    /** Bounds of the Analyze command. */
    public static final Limits DEFAULT_LIMITS = new Limits(200_000, 256L << 20);
    /** Bounds of the analysis run after each save: smaller, it only warns. */
    public static final Limits SAVE_LIMITS = new Limits(100_000, 128L << 20);
    /** Shown before any report; each report then states its own abstraction. */
    public static final String ABSTRACTION = "Guards and triggers are abstracted as nondeterministic choice:"
            + " every enabled transition may fire, so a listed sequence may be impossible at run time.";

    private final Supplier<PetriNet> net;
    private final NetCanvasViewModel canvas;
    private final Function<String, Optional<PetriNet>> library;
    private final Executor background;
    private final Executor ui;
    private final ObservableList<AnalysisProblem> problems = FXCollections.observableArrayList();
    private final ObjectProperty<AnalysisProblem> selected = new SimpleObjectProperty<>();
    private final ObjectProperty<Limits> limits = new SimpleObjectProperty<>(DEFAULT_LIMITS);
    private final BooleanProperty running = new SimpleBooleanProperty();
    private final BooleanProperty stale = new SimpleBooleanProperty();
    private final StringProperty summary = new SimpleStringProperty("Not analysed yet. Use Analyze.");
    private final StringProperty abstraction = new SimpleStringProperty(ABSTRACTION);
    private final FiringPlayerViewModel player;
    private Optional<AnalysisReport> report = Optional.empty();
    private PetriNet analysed;
    // the latest analysis's stop flag (one per run: Stop never reaches a later run)
    private java.util.concurrent.atomic.AtomicBoolean stopRequested = new java.util.concurrent.atomic.AtomicBoolean();
    private int runs;
    private int changes;

    /**
     * @param net     the document's net now (called on the UI thread when a run starts)
     * @param library resolves the nets that {@code <run net=...>} calls, for checking their arguments
     */
    public AnalysisViewModel(Supplier<PetriNet> net, NetCanvasViewModel canvas,
                             Function<String, Optional<PetriNet>> library, Executor background, Executor ui) {
        this.net = net;
        this.canvas = canvas;
        this.library = library;
        this.background = background;
        this.ui = ui;
        this.player = new FiringPlayerViewModel(canvas::showPlayedMarking, canvas::clearPlayedMarking);
        selected.addListener((o, a, p) -> show(p));
    }

    /** The Analyze command, with {@link #limitsProperty()}. */
    public void analyze() {
        analyze(limits.get(), r -> { });
    }

    /**
     * Analyses the current net within {@code bounds}; {@code then} receives the rows (on the UI executor)
     * once they are listed. A run superseded by a later one lists nothing but still hands its rows to
     * {@code then}: they are true of the net it analysed.
     */
    public void analyze(Limits bounds, Consumer<List<AnalysisProblem>> then) {
        PetriNet snapshot;
        try {
            snapshot = net.get();
        } catch (RuntimeException e) {
            summary.set("Cannot analyse: " + e.getMessage());
            return;
        }
        int run = ++runs;
        int changesAtStart = changes;
        running.set(true);
        summary.set("Analysing " + snapshot.name() + " (at most " + bounds.maxStates() + " states)...");
        var stop = new java.util.concurrent.atomic.AtomicBoolean();
        stopRequested = stop;
        Analyzer.Options options = new Analyzer.Options(bounds, Invariants.DEFAULT_MAX_ROWS, Optional.of(library))
                .withCancel(stop::get);
        background.execute(() -> {
            AnalysisReport r;
            try {
                r = Analyzer.analyzeBinary(snapshot, options);
            } catch (RuntimeException e) {
                ui.execute(() -> failed(run, snapshot, e, then));
                return;
            }
            ui.execute(() -> apply(run, changesAtStart, snapshot, r, then));
        });
    }

    private void apply(int run, int changesAtStart, PetriNet snapshot, AnalysisReport r,
                       Consumer<List<AnalysisProblem>> then) {
        if (run != runs) {
            then.accept(AnalysisProblems.of(r)); // still true of the net it analysed (e.g. the file saved)
            return;
        }
        running.set(false);
        selected.set(null);
        report = Optional.of(r);
        analysed = snapshot;
        List<AnalysisProblem> rows = AnalysisProblems.of(r);
        problems.setAll(rows);
        stale.set(changes != changesAtStart);
        abstraction.set("Abstraction: " + r.abstraction() + ".");
        long count = rows.stream().filter(p -> p.severity() == AnalysisProblem.Severity.PROBLEM).count();
        long warnings = rows.size() - count;
        summary.set(r.net() + ": " + r.states() + " states, " + r.edges() + " edges"
                + (r.complete() ? ", complete" : ", INCOMPLETE (" + r.stopReason() + ")") + " \u2014 "
                + (count == 0 ? "no problem found" : count + (count == 1 ? " problem" : " problems"))
                + (warnings == 0 ? "" : ", " + warnings + (warnings == 1 ? " warning" : " warnings"))
                + (stale.get() ? " (the net was edited since; analyse again)" : ""));
        then.accept(rows);
    }

    private void failed(int run, PetriNet snapshot, RuntimeException e, Consumer<List<AnalysisProblem>> then) {
        List<AnalysisProblem> rows = List.of(new AnalysisProblem(AnalysisProblem.Kind.FAILED,
                AnalysisProblem.Severity.WARNING, "Cannot analyse " + snapshot.name() + ": " + e.getMessage()
                        + " (see the Problems panel)", List.of(), List.of(), java.util.Map.of()));
        if (run != runs) {
            then.accept(rows);
            return;
        }
        running.set(false);
        selected.set(null);
        report = Optional.empty();
        analysed = snapshot;
        problems.setAll(rows);
        summary.set("Analysis failed: " + e.getMessage());
        then.accept(rows);
    }

    private void show(AnalysisProblem p) {
        if (p == null) {
            player.clear();
            canvas.setHighlighted(Set.of());
            return;
        }
        canvas.setHighlighted(p.elements().stream().collect(Collectors.toSet()));
        if (p.hasWitness() && analysed != null) {
            try {
                player.load(analysed, p.sequence());
            } catch (IllegalArgumentException e) {
                player.clear();
                summary.set("Cannot replay this sequence: " + e.getMessage());
            }
        } else {
            player.clear();
        }
    }

    /**
     * The Stop command: the running analysis ends within a few thousand states and lists what it found so
     * far as an incomplete result ("cancelled"). Nothing happens when none is running.
     */
    public void stop() {
        if (running.get() && !stopRequested.getAndSet(true)) {
            summary.set(summary.get().replaceFirst("\\.\\.\\.$", "") + " \u2014 stopping...");
        }
    }

    /**
     * The document was edited: the overlay and highlight go (they may no longer match it) and the list,
     * kept, is flagged stale.
     */
    public void documentChanged() {
        changes++;
        selected.set(null);
        if (report.isPresent() || !problems.isEmpty()) {
            stale.set(true);
            if (!summary.get().endsWith("analyse again)")) {
                summary.set(summary.get() + " (the net was edited since; analyse again)");
            }
        }
    }

    /** Another document was opened: forget everything. */
    public void reset() {
        stopRequested.set(true);
        runs++;
        changes++;
        selected.set(null);
        problems.clear();
        report = Optional.empty();
        analysed = null;
        running.set(false);
        stale.set(false);
        summary.set("Not analysed yet. Use Analyze.");
        abstraction.set(ABSTRACTION);
    }

    public ObservableList<AnalysisProblem> problems() {
        return problems;
    }

    public ObjectProperty<AnalysisProblem> selectedProperty() {
        return selected;
    }

    /** Selects a row (null to clear): highlight and player follow. */
    public void select(AnalysisProblem p) {
        selected.set(p);
    }

    public ObjectProperty<Limits> limitsProperty() {
        return limits;
    }

    public BooleanProperty runningProperty() {
        return running;
    }

    public BooleanProperty staleProperty() {
        return stale;
    }

    public StringProperty summaryProperty() {
        return summary;
    }

    public StringProperty abstractionProperty() {
        return abstraction;
    }

    public Optional<AnalysisReport> report() {
        return report;
    }

    public FiringPlayerViewModel player() {
        return player;
    }
}
