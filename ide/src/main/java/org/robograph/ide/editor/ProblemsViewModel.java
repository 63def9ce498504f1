package org.robograph.ide.editor;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.function.Consumer;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.nets.validation.ElementRef;
import org.robograph.nets.validation.NetProblem;
import org.robograph.nets.validation.NetValidator;

/**
 * The problems panel: the net validator's problems plus the catalog checks, refreshed after every
 * edit, followed by the warnings of the last analysis on save (kept until the next save). Choosing a
 * row selects its element.
 */
public final class ProblemsViewModel {
    private final ObservableList<ProblemRow> rows = FXCollections.observableArrayList();
    private List<ProblemRow> validation = List.of();
    private List<ProblemRow> analysisWarnings = List.of();
    private final Consumer<ElementKey> select;

    public ProblemsViewModel(Consumer<ElementKey> select) {
        this.select = select;
    }

    public ObservableList<ProblemRow> rows() {
        return rows;
    }

    /** Recomputes the problems of {@code doc}; returns the elements that have any. */
    public Set<ElementKey> refresh(NetDocument doc, MessageCatalog catalog) {
        List<ProblemRow> list = new ArrayList<>();
        for (NetProblem p : NetValidator.validate(doc.toNet())) {
            list.add(new ProblemRow(keyOf(doc, p.element()), p.message()));
        }
        list.addAll(CatalogChecks.check(doc, catalog));
        validation = List.copyOf(list);
        showRows();
        Set<ElementKey> keys = new HashSet<>();
        list.forEach(r -> r.element().ifPresent(keys::add));
        return keys;
    }

    /** Replaces the warnings of the analysis on save (shown after the validation problems). */
    public void setAnalysisWarnings(List<ProblemRow> warnings) {
        analysisWarnings = List.copyOf(warnings);
        showRows();
    }

    public List<ProblemRow> analysisWarnings() {
        return analysisWarnings;
    }

    private void showRows() {
        List<ProblemRow> all = new ArrayList<>(validation);
        all.addAll(analysisWarnings);
        rows.setAll(all);
    }

    /** Selects the element a row names; false when it names none (a net-level problem). */
    public boolean choose(ProblemRow row) {
        row.element().ifPresent(select);
        return row.element().isPresent();
    }

    static Optional<ElementKey> keyOf(NetDocument doc, ElementRef ref) {
        return switch (ref.kind()) {
            case PLACE -> Optional.of(ElementKey.place(ref.id()));
            case TRANSITION -> Optional.of(ElementKey.transition(ref.id()));
            case ARC -> doc.arcs().stream().filter(a -> a.label().equals(ref.id())).findFirst().map(ArcEdge::key);
            default -> Optional.empty();
        };
    }
}
