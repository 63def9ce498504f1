package org.robograph.ide.editor;

import java.io.File;
import java.nio.file.Path;
import java.util.Optional;
import javafx.scene.control.Alert;
import javafx.scene.control.ButtonBar;
import javafx.scene.control.ButtonType;
import javafx.stage.FileChooser;
import javafx.stage.Window;

/** {@link EditorPrompts} answered with JavaFX dialogs. */
public final class DialogPrompts implements EditorPrompts {
    private final java.util.function.Supplier<Window> owner;
    private File lastDir;

    public DialogPrompts(java.util.function.Supplier<Window> owner) {
        this.owner = owner;
    }

    @Override
    public Unsaved unsavedChanges(String netName) {
        ButtonType save = new ButtonType("Save", ButtonBar.ButtonData.YES);
        ButtonType discard = new ButtonType("Don't save", ButtonBar.ButtonData.NO);
        Alert a = new Alert(Alert.AlertType.CONFIRMATION, "Save the changes to " + netName + "?", save, discard,
                ButtonType.CANCEL);
        a.initOwner(owner.get());
        a.setHeaderText("Unsaved changes");
        Optional<ButtonType> r = a.showAndWait();
        if (r.isEmpty() || r.get() == ButtonType.CANCEL) {
            return Unsaved.CANCEL;
        }
        return r.get() == save ? Unsaved.SAVE : Unsaved.DISCARD;
    }

    private FileChooser chooser(String title) {
        FileChooser c = new FileChooser();
        c.setTitle(title);
        c.getExtensionFilters().addAll(new FileChooser.ExtensionFilter("RoboGraph nets", "*.net.xml"),
                new FileChooser.ExtensionFilter("All files", "*.*"));
        if (lastDir != null) {
            c.setInitialDirectory(lastDir);
        }
        return c;
    }

    @Override
    public Optional<Path> chooseFileToOpen() {
        File f = chooser("Open net").showOpenDialog(owner.get());
        return remember(f);
    }

    @Override
    public Optional<Path> chooseFileToSave(String suggestedName) {
        FileChooser c = chooser("Save net");
        c.setInitialFileName(suggestedName);
        return remember(c.showSaveDialog(owner.get()));
    }

    /** A save dialog for exports with the given extension. */
    public Optional<Path> chooseExport(String description, String extension, String suggestedName) {
        FileChooser c = new FileChooser();
        c.setTitle("Export " + description);
        c.getExtensionFilters().add(new FileChooser.ExtensionFilter(description, "*." + extension));
        c.setInitialFileName(suggestedName + "." + extension);
        return remember(c.showSaveDialog(owner.get()));
    }

    private Optional<Path> remember(File f) {
        if (f == null) {
            return Optional.empty();
        }
        lastDir = f.getParentFile();
        return Optional.of(f.toPath());
    }

    @Override
    public void showError(String title, String message) {
        Alert a = new Alert(Alert.AlertType.ERROR, message, ButtonType.OK);
        a.initOwner(owner.get());
        a.setHeaderText(title);
        a.showAndWait();
    }
}
