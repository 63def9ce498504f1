package org.robograph.ide.editor;

import java.nio.file.Path;
import java.util.Optional;

/**
 * The questions the editor asks the user: the view answers with dialogs, tests with stubs.
 */
public interface EditorPrompts {
    enum Unsaved { SAVE, DISCARD, CANCEL }

    /** The document has unsaved changes: save them, throw them away, or cancel the action? */
    Unsaved unsavedChanges(String netName);

    Optional<Path> chooseFileToOpen();

    Optional<Path> chooseFileToSave(String suggestedName);

    void showError(String title, String message);
}
