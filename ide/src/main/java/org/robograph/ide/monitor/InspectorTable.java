package org.robograph.ide.monitor;

import java.util.List;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.scene.control.TableColumn;
import javafx.scene.control.TableView;

/** The inspector: the last message seen of each type a transition waits for (type, sender, time, fields). */
final class InspectorTable extends TableView<SeenMessage> {
    InspectorTable() {
        setId("monitor-inspector");
        setPlaceholder(new javafx.scene.control.Label("No awaited message seen yet."));
        column("type", SeenMessageCell.TYPE);
        column("from", SeenMessageCell.FROM);
        column("time", SeenMessageCell.TIME);
        column("fields", SeenMessageCell.FIELDS);
        setPrefHeight(120);
    }

    void show(List<SeenMessage> messages) {
        if (!messages.equals(getItems())) {
            getItems().setAll(messages);
        }
    }

    private void column(String title, SeenMessageCell which) {
        TableColumn<SeenMessage, String> c = new TableColumn<>(title);
        c.setCellValueFactory(v -> new ReadOnlyStringWrapper(which.text(v.getValue())));
        getColumns().add(c);
    }

    private enum SeenMessageCell {
        TYPE, FROM, TIME, FIELDS;

        String text(SeenMessage m) {
            return switch (this) {
                case TYPE -> m.type();
                case FROM -> m.from();
                case TIME -> m.time().toString();
                case FIELDS -> String.valueOf(m.fields());
            };
        }
    }
}
