package org.robograph.ide.editor;

import javafx.scene.control.ListView;

/** The validation problems; clicking one selects its element on the canvas. */
public final class ProblemsView extends ListView<ProblemRow> {
    public ProblemsView(ProblemsViewModel vm, Runnable afterSelect) {
        super(vm.rows());
        setId("problems");
        setPrefHeight(110);
        setPlaceholder(new javafx.scene.control.Label("No problems."));
        setOnMouseClicked(e -> {
            ProblemRow row = getSelectionModel().getSelectedItem();
            if (row != null && vm.choose(row)) {
                afterSelect.run();
            }
        });
    }
}
