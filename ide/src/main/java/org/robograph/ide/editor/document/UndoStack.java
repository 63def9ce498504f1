package org.robograph.ide.editor.document;

import java.util.ArrayDeque;
import java.util.Deque;
import java.util.Optional;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.List;

/**
 * Runs {@link EditCommand}s on one document and keeps them for undo and redo. Knows whether the
 * document differs from what was last saved (the save point).
 */
public final class UndoStack {
    private final NetDocument doc;
    private final Deque<EditCommand> done = new ArrayDeque<>();
    private final Deque<EditCommand> undone = new ArrayDeque<>();
    private final List<Runnable> listeners = new CopyOnWriteArrayList<>();
    /** Depth of {@link #done} at the save point; -1 when the save point can no longer be reached. */
    private int savedDepth;

    public UndoStack(NetDocument doc) {
        this.doc = doc;
    }

    public NetDocument document() {
        return doc;
    }

    public void execute(EditCommand command) {
        command.apply(doc);
        record(command);
    }

    /** Records a command whose effect is already in the document (a drag that previewed its move). */
    public void pushApplied(EditCommand command) {
        record(command);
    }

    private void record(EditCommand command) {
        if (savedDepth > done.size()) {
            savedDepth = -1;
        }
        done.push(command);
        undone.clear();
        doc.fireChanged();
        fire();
    }

    public boolean canUndo() {
        return !done.isEmpty();
    }

    public boolean canRedo() {
        return !undone.isEmpty();
    }

    public Optional<String> undoDescription() {
        return Optional.ofNullable(done.peek()).map(EditCommand::description);
    }

    public Optional<String> redoDescription() {
        return Optional.ofNullable(undone.peek()).map(EditCommand::description);
    }

    public void undo() {
        EditCommand c = done.poll();
        if (c != null) {
            c.revert(doc);
            undone.push(c);
            doc.fireChanged();
            fire();
        }
    }

    public void redo() {
        EditCommand c = undone.poll();
        if (c != null) {
            c.apply(doc);
            done.push(c);
            doc.fireChanged();
            fire();
        }
    }

    public void markSaved() {
        savedDepth = done.size();
        fire();
    }

    public boolean isDirty() {
        return savedDepth != done.size();
    }

    public void addListener(Runnable listener) {
        listeners.add(listener);
    }

    private void fire() {
        for (Runnable l : listeners) {
            l.run();
        }
    }
}
