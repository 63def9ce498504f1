package org.robograph.ide.editor;

import javafx.scene.control.ListView;

/** The validation problems; clicking one selects its element on the canvas. */
public final class ProblemsView extends ListView<ProblemRow> {
    /** {@code afterSelect} runs when a row selected an element, {@code netLevel} when it names the net. */
    public ProblemsView(ProblemsViewModel vm, Runnable afterSelect, Runnable netLevel) {
        super(vm.rows());
        setId("problems");
        setPrefHeight(110);
        setPlaceholder(new javafx.scene.control.Label("No problems."));
        setOnMouseClicked(e -> {
            ProblemRow row = getSelectionModel().getSelectedItem();
            if (row != null) {
                if (vm.choose(row)) {
                    afterSelect.run();
                } else {
                    netLevel.run();
                }
            }
        });
    }
}
