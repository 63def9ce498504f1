package org.robograph.ide.app;

import javafx.geometry.Insets;
import javafx.scene.control.Label;
import javafx.scene.layout.StackPane;

/** What a mode that is not written yet shows: a plain statement that it is not available yet. */
public final class PlaceholderView extends StackPane {
    public PlaceholderView(Mode mode, String text) {
        setId("placeholder-" + mode.name().toLowerCase().replace('_', '-'));
        Label l = new Label(text);
        l.setId("placeholder-text");
        l.setWrapText(true);
        l.setMaxWidth(520);
        l.setStyle("-fx-font-size: 14px; -fx-text-fill: #374151;");
        setPadding(new Insets(40));
        getChildren().add(l);
    }
}
