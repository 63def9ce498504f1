package org.robograph.ide.editor;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.function.Supplier;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import org.robograph.ide.canvas.Labels;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.Edits;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.ide.editor.document.TransitionNode;
import org.robograph.ide.editor.document.UndoStack;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.Trigger;

/**
 * The property panel of the selected element. Properties show the element; the {@code commit*}
 * methods turn what the user entered into one undoable command each. The guard is checked as it is
 * typed. Actions are listed as short forms and edited one at a time in {@link #actionForm()}.
 */
public final class PropertiesViewModel {
    public enum Kind { NONE, MULTIPLE, PLACE, TRANSITION, ARC }

    public enum TriggerKind { IMMEDIATE, MESSAGE, TIMER }

    private final Supplier<UndoStack> stack;
    private final MessageCatalog catalog;
    private final ObjectProperty<Kind> kind = new SimpleObjectProperty<>(Kind.NONE);
    private final StringProperty id = new SimpleStringProperty("");
    private final StringProperty idProblem = new SimpleStringProperty("");
    private final StringProperty name = new SimpleStringProperty("");
    private final BooleanProperty marked = new SimpleBooleanProperty();
    private final BooleanProperty isFinal = new SimpleBooleanProperty();
    private final StringProperty priority = new SimpleStringProperty("0");
    private final ObjectProperty<TriggerKind> triggerKind = new SimpleObjectProperty<>(TriggerKind.IMMEDIATE);
    private final StringProperty triggerName = new SimpleStringProperty("");
    private final StringProperty triggerFrom = new SimpleStringProperty("");
    private final StringProperty guard = new SimpleStringProperty("");
    private final StringProperty guardProblem = new SimpleStringProperty("");
    private final ObjectProperty<ArcKind> arcKind = new SimpleObjectProperty<>(ArcKind.NORMAL);
    private final ObservableList<String> actions = FXCollections.observableArrayList();
    private final IntegerProperty actionIndex = new SimpleIntegerProperty(-1);
    private final BooleanProperty actionIsNew = new SimpleBooleanProperty();
    private final ActionFormViewModel form;
    private ElementKey shown;
    /** True while the properties are filled from the document: controls echo those changes, commits must not. */
    private boolean loading;
    private java.util.function.Consumer<ElementKey> reselect = k -> { };

    public PropertiesViewModel(Supplier<UndoStack> stack, MessageCatalog catalog, NetLibrary library) {
        this.stack = stack;
        this.catalog = catalog;
        this.form = new ActionFormViewModel(catalog, library, () -> CatalogChecks.declared(doc()),
                this::triggerMessage);
        guard.addListener((o, a, g) -> checkGuard());
        triggerName.addListener((o, a, g) -> checkGuard());
        triggerKind.addListener((o, a, g) -> checkGuard());
    }

    private NetDocument doc() {
        return stack.get().document();
    }

    /** Who selects an element again after its id changed (the canvas). */
    public void onRenamed(java.util.function.Consumer<ElementKey> select) {
        this.reselect = select;
    }

    /** Shows the selection: one element, several, or none. */
    public void show(java.util.Collection<ElementKey> selection) {
        if (selection.size() != 1) {
            shown = null;
            kind.set(selection.isEmpty() ? Kind.NONE : Kind.MULTIPLE);
            actions.clear();
            actionIndex.set(-1);
            return;
        }
        ElementKey next = selection.iterator().next();
        if (!next.equals(shown)) {
            actionIndex.set(-1);
            actionIsNew.set(false);
        }
        shown = next;
        reload();
    }

    /** Re-reads the shown element (after undo, redo, or any edit). */
    public void reload() {
        loading = true;
        try {
            load();
        } finally {
            loading = false;
        }
    }

    private void load() {
        if (shown == null || stack.get() == null || !doc().contains(shown)) {
            shown = null;
            kind.set(Kind.NONE);
            actions.clear();
            return;
        }
        idProblem.set("");
        if (shown.kind() == ElementKey.Kind.ARC) {
            ArcEdge a = doc().arc(shown).orElseThrow();
            kind.set(Kind.ARC);
            id.set(a.label());
            arcKind.set(a.kind());
            actions.clear();
            return;
        }
        NetNode n = doc().nodeOrNull(shown.id());
        id.set(n.id());
        name.set(n.name());
        if (n instanceof PlaceNode p) {
            kind.set(Kind.PLACE);
            marked.set(p.marked());
            isFinal.set(p.isFinal());
            triggerKind.set(TriggerKind.IMMEDIATE);
            triggerName.set("");
            guard.set("");
        } else {
            TransitionNode t = (TransitionNode) n;
            kind.set(Kind.TRANSITION);
            priority.set(Integer.toString(t.priority()));
            if (t.trigger().isEmpty()) {
                triggerKind.set(TriggerKind.IMMEDIATE);
                triggerName.set("");
                triggerFrom.set("");
            } else if (t.trigger().get() instanceof Trigger.OnMessage m) {
                triggerKind.set(TriggerKind.MESSAGE);
                triggerName.set(m.type());
                triggerFrom.set(m.from().orElse(""));
            } else {
                triggerKind.set(TriggerKind.TIMER);
                triggerName.set(((Trigger.OnTimer) t.trigger().get()).name());
                triggerFrom.set("");
            }
            guard.set(t.guard().map(Expr::source).orElse(""));
        }
        int keep = actionIndex.get();
        actions.setAll(n.actions().stream().map(Labels::shortForm).toList());
        if (keep >= 0 && keep < actions.size() && !actionIsNew.get()) {
            form.load(n.actions().get(keep));
        } else if (!actionIsNew.get()) {
            actionIndex.set(-1);
        }
        checkGuard();
    }

    private Optional<MessageType> triggerMessage() {
        if (triggerKind.get() == TriggerKind.MESSAGE) {
            return catalog.type(triggerName.get().strip());
        }
        return Optional.empty();
    }

    private void checkGuard() {
        if (stack.get() == null || guard.get() == null || guard.get().isBlank()) {
            guardProblem.set("");
            return;
        }
        guardProblem.set(String.join("; ", ExpressionChecker.check(guard.get(), CatalogChecks.declared(doc()),
                triggerMessage())));
    }

    // ---------------- commits: one command each ----------------

    private NetNode node() {
        return doc().nodeOrNull(shown.id());
    }

    private boolean inactive() {
        return loading || shown == null || stack.get() == null || !doc().contains(shown);
    }

    private void replace(String what, NetNode after) {
        NetNode before = node();
        if (!before.equals(after)) {
            stack.get().execute(Edits.replace(what + " of " + Labels.kindWord(before) + " '" + before.id() + "'",
                    before, after));
        }
    }

    /** Changes the id; refused (with {@link #idProblemProperty()}) when it is taken or malformed. */
    public boolean commitId() {
        if (inactive()) {
            return false;
        }
        String newId = id.get().strip();
        if (!shown.isNode() || newId.equals(shown.id())) {
            return false;
        }
        if (!newId.matches("[A-Za-z_][A-Za-z0-9_.-]*")) {
            idProblem.set("an id starts with a letter or '_'");
            return false;
        }
        if (doc().node(newId).isPresent()) {
            idProblem.set("id '" + newId + "' is taken");
            return false;
        }
        String old = shown.id();
        ElementKey renamed = new ElementKey(shown.kind(), newId);
        stack.get().execute(Edits.changeId(old, newId));
        idProblem.set("");
        reselect.accept(renamed);
        return true;
    }

    public void commitName() {
        if (inactive()) {
            return;
        }
        NetNode n = node();
        replace("name", n instanceof PlaceNode p ? p.withName(name.get()) : ((TransitionNode) n).withName(name.get()));
    }

    public void commitMarked() {
        if (inactive()) {
            return;
        }
        replace("mark", ((PlaceNode) node()).withMarked(marked.get()));
    }

    public void commitFinal() {
        if (inactive()) {
            return;
        }
        replace("final", ((PlaceNode) node()).withFinal(isFinal.get()));
    }

    public boolean commitPriority() {
        if (inactive()) {
            return false;
        }
        try {
            replace("priority", ((TransitionNode) node()).withPriority(Integer.parseInt(priority.get().strip())));
            return true;
        } catch (NumberFormatException e) {
            priority.set(Integer.toString(((TransitionNode) node()).priority()));
            return false;
        }
    }

    public void commitTrigger() {
        if (inactive()) {
            return;
        }
        String n = triggerName.get().strip();
        Optional<Trigger> t = switch (triggerKind.get()) {
            case IMMEDIATE -> Optional.empty();
            case MESSAGE -> n.isEmpty() ? Optional.empty() : Optional.of(new Trigger.OnMessage(n,
                    triggerFrom.get().isBlank() ? Optional.empty() : Optional.of(triggerFrom.get().strip())));
            case TIMER -> n.isEmpty() ? Optional.empty() : Optional.of(new Trigger.OnTimer(n));
        };
        replace("trigger", ((TransitionNode) node()).withTrigger(t));
    }

    public void commitGuard() {
        if (inactive()) {
            return;
        }
        String g = guard.get().strip();
        replace("guard", ((TransitionNode) node()).withGuard(g.isEmpty() ? Optional.empty() : Optional.of(Expr.of(g))));
    }

    public void commitArcKind() {
        if (inactive()) {
            return;
        }
        ArcEdge a = doc().arc(shown).orElseThrow();
        if (a.kind() != arcKind.get()) {
            stack.get().execute(Edits.replace("arc kind", a, a.withKind(arcKind.get())));
        }
    }

    // ---------------- actions ----------------

    /** Opens the form on action {@code i} of the element. */
    public void editAction(int i) {
        actionIsNew.set(false);
        actionIndex.set(i);
        if (i >= 0 && i < node().actions().size()) {
            form.load(node().actions().get(i));
        }
    }

    /** Opens the form on a new action of {@code k}; {@link #applyAction()} appends it. */
    public void newAction(ActionKind k) {
        actionIsNew.set(true);
        actionIndex.set(node().actions().size());
        form.start(k);
    }

    /**
     * Writes the form into the element's action list (one command). Expression problems do not stop it
     * (they stay listed at the element, as in the problems panel); a missing name does.
     */
    public boolean applyAction() {
        form.isValid();
        if (form.targetProperty().get().isBlank() && form.kindProperty().get() != ActionKind.CANCEL
                && form.kindProperty().get() != ActionKind.LOG) {
            return false;
        }
        List<Action> list = new ArrayList<>(node().actions());
        Action a = form.toAction();
        int i = actionIndex.get();
        if (actionIsNew.get() || i >= list.size()) {
            list.add(a);
            i = list.size() - 1;
        } else {
            list.set(i, a);
        }
        boolean added = actionIsNew.get();
        actionIsNew.set(false);
        actionIndex.set(i);
        setActions((added ? "add " : "change ") + "action", list);
        return true;
    }

    public void removeAction(int i) {
        List<Action> list = new ArrayList<>(node().actions());
        if (i >= 0 && i < list.size()) {
            list.remove(i);
            actionIndex.set(-1);
            actionIsNew.set(false);
            setActions("remove action", list);
        }
    }

    public void moveAction(int i, int delta) {
        List<Action> list = new ArrayList<>(node().actions());
        int j = i + delta;
        if (i >= 0 && i < list.size() && j >= 0 && j < list.size()) {
            list.add(j, list.remove(i));
            actionIndex.set(j);
            setActions("reorder actions", list);
        }
    }

    private void setActions(String what, List<Action> list) {
        NetNode n = node();
        replace(what, n instanceof PlaceNode p ? p.withActions(list) : ((TransitionNode) n).withActions(list));
    }

    // ---------------- properties ----------------

    public ObjectProperty<Kind> kindProperty() {
        return kind;
    }

    public StringProperty idProperty() {
        return id;
    }

    public StringProperty idProblemProperty() {
        return idProblem;
    }

    public StringProperty nameProperty() {
        return name;
    }

    public BooleanProperty markedProperty() {
        return marked;
    }

    public BooleanProperty finalProperty() {
        return isFinal;
    }

    public StringProperty priorityProperty() {
        return priority;
    }

    public ObjectProperty<TriggerKind> triggerKindProperty() {
        return triggerKind;
    }

    /** The message type, or the timer name. */
    public StringProperty triggerNameProperty() {
        return triggerName;
    }

    public StringProperty triggerFromProperty() {
        return triggerFrom;
    }

    public StringProperty guardProperty() {
        return guard;
    }

    public StringProperty guardProblemProperty() {
        return guardProblem;
    }

    public ObjectProperty<ArcKind> arcKindProperty() {
        return arcKind;
    }

    public ObservableList<String> actions() {
        return actions;
    }

    public IntegerProperty actionIndexProperty() {
        return actionIndex;
    }

    public ActionFormViewModel actionForm() {
        return form;
    }

    public List<String> messageTypes() {
        return catalog.typeNames();
    }
}
