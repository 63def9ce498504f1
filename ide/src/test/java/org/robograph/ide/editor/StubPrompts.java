package org.robograph.ide.editor;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/** Prompts answered by the test: a fixed answer to "unsaved changes?", and the files to pick. */
final class StubPrompts implements EditorPrompts {
    Unsaved answer = Unsaved.CANCEL;
    Path toOpen;
    Path toSave;
    int unsavedAsked;
    final List<String> errors = new ArrayList<>();

    @Override
    public Unsaved unsavedChanges(String netName) {
        unsavedAsked++;
        return answer;
    }

    @Override
    public Optional<Path> chooseFileToOpen() {
        return Optional.ofNullable(toOpen);
    }

    @Override
    public Optional<Path> chooseFileToSave(String suggestedName) {
        return Optional.ofNullable(toSave);
    }

    @Override
    public void showError(String title, String message) {
        errors.add(title + ": " + message);
    }
}
