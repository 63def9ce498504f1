package org.robograph.ide.editor;

import javafx.beans.property.StringProperty;
import javafx.scene.control.Label;
import javafx.scene.control.TextField;

/** Small helpers the panels share: committing text fields, problem labels. */
final class Forms {
    private Forms() {
    }

    /** A text field bound to {@code value} that calls {@code commit} on Enter and when it loses focus. */
    static TextField field(String id, StringProperty value, Runnable commit) {
        TextField f = new TextField();
        f.setId(id);
        f.textProperty().bindBidirectional(value);
        if (commit != null) {
            f.setOnAction(e -> commit.run());
            f.focusedProperty().addListener((o, was, now) -> {
                if (!now) {
                    commit.run();
                }
            });
        }
        return f;
    }

    /** A red label showing {@code problem}, hidden while it is empty. */
    static Label problem(String id, StringProperty problem) {
        Label l = new Label();
        l.setId(id);
        l.setWrapText(true);
        l.setStyle("-fx-text-fill: #e11d48; -fx-font-size: 11px;");
        l.textProperty().bind(problem);
        l.visibleProperty().bind(problem.isNotEmpty());
        l.managedProperty().bind(l.visibleProperty());
        return l;
    }
}
