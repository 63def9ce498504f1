package org.robograph.ide.app;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;
import java.util.concurrent.CompletableFuture;
import javafx.beans.property.ObjectProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.dispatch.runner.InvalidInputException;
import org.robograph.ide.editor.EditorViewModel;
import org.robograph.ide.editor.MessageCatalog;
import org.robograph.ide.editor.OfflineRun;
import org.robograph.ide.monitor.MonitorViewModel;
import org.robograph.ide.monitor.OperatorActions;
import org.robograph.ide.monitor.TaskRequests;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetFormatException;

/**
 * The editor's commands that reach beyond it: <b>Run</b> sends {@code Run_Petri_Net} for the open net
 * to a dispatcher over the monitor's connection and switches to the monitor once accepted; <b>Offline
 * run</b> runs the net as edited on an events file with dispatch's offline runner and animates the
 * top-level firings on the canvas (the Analysis tab's player). The broker's catalog, when the monitor
 * connects, joins the editor's palette.
 */
public final class RunCommands {
    private final EditorViewModel editor;
    private final MonitorViewModel monitor;
    private final ObjectProperty<Mode> mode;
    private final NetLibrary library;
    private final StringProperty status = new SimpleStringProperty("");

    RunCommands(EditorViewModel editor, MonitorViewModel monitor, ObjectProperty<Mode> mode, NetLibrary library) {
        this.editor = editor;
        this.monitor = monitor;
        this.mode = mode;
        this.library = library;
        monitor.onCatalog(entries -> {
            try {
                editor.catalog().mergeLive(MessageCatalog.fromBroker(entries), "broker " + monitor.connectedTo());
                status.set("Palette: " + editor.catalog().source());
            } catch (IllegalArgumentException e) {
                status.set("The broker's catalog was not usable: " + e.getMessage());
            }
        });
    }

    /** What the last Run / Offline run / catalog update gave. */
    public StringProperty statusProperty() {
        return status;
    }

    /** The open net's parameters as an argument template ({@code x=, y=}) for the Run field. */
    public String argumentTemplate() {
        return editor.document().header().parameters().stream().map(p -> p.name() + "=")
                .reduce((a, b) -> a + ", " + b).orElse("");
    }

    /** Run: the open net (by name, as the dispatcher's library knows it) on {@code dispatcher}. */
    public CompletableFuture<OperatorActions.Outcome> run(String dispatcher, String args, int priority, String runMode) {
        String name = editor.document().header().name();
        if (dispatcher == null || dispatcher.isBlank()) {
            return done(new OperatorActions.Outcome(false, "Run: connect the monitor and choose a dispatcher first."));
        }
        String unsaved = editor.dirtyProperty().get() ? " (unsaved edits: the dispatcher runs the " + name
                + " its library has)" : "";
        status.set("Running " + name + " on " + dispatcher + unsaved + "...");
        return monitor.startTask(dispatcher, name, "", args, priority, runMode).thenApply(o -> {
            status.set(o.text() + unsaved);
            if (o.ok()) {
                mode.set(Mode.MONITOR);
            }
            return o;
        });
    }

    /** Offline run: the net as edited on {@code events}; the firings play on the canvas. */
    public OfflineRun.Result offlineRun(Path events, String args) {
        try {
            PetriNet net = editor.document().toNet();
            Map<String, Object> parsed = TaskRequests.parseArgs(args);
            OfflineRun.Result r = OfflineRun.run(net, parsed, new LibraryNetSource(library), events);
            editor.analysis().player().load(net, r.fired());
            editor.analysis().player().play();
            status.set(r.summary() + " - playing on the canvas (Analysis tab).");
            return r;
        } catch (IOException | NetFormatException | InvalidInputException | IllegalArgumentException e) {
            status.set("Offline run: " + e.getMessage());
            return new OfflineRun.Result("Offline run: " + e.getMessage(), java.util.List.of(), "");
        }
    }

    private CompletableFuture<OperatorActions.Outcome> done(OperatorActions.Outcome o) {
        status.set(o.text());
        return CompletableFuture.completedFuture(o);
    }
}
