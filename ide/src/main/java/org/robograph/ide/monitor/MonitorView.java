package org.robograph.ide.monitor;

import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import javafx.beans.property.ReadOnlyStringWrapper;
import javafx.collections.FXCollections;
import javafx.collections.ListChangeListener;
import javafx.collections.MapChangeListener;
import javafx.geometry.Orientation;
import javafx.scene.control.Button;
import javafx.scene.control.ComboBox;
import javafx.scene.control.Label;
import javafx.scene.control.ListView;
import javafx.scene.control.PasswordField;
import javafx.scene.control.SplitPane;
import javafx.scene.control.Tab;
import javafx.scene.control.TabPane;
import javafx.scene.control.TableColumn;
import javafx.scene.control.TableView;
import javafx.scene.control.TextArea;
import javafx.scene.control.TextField;
import javafx.scene.control.ToolBar;
import javafx.scene.layout.BorderPane;
import javafx.scene.layout.Priority;
import javafx.scene.layout.VBox;
import org.robograph.ide.canvas.MarkedNetPane;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Transition;

/**
 * The Monitor mode: connect bar, a tab per instance (grouped per dispatcher: tabs ordered by dispatcher)
 * with the live marking and the last fired transition, the queue of each dispatcher, the variables of the
 * selected instance, "why isn't it firing?" for a chosen transition with the inspector of the messages it
 * waits for, and the operator's actions ({@link OperatorBar}). The connect bar edits the remembered settings.
 */
public final class MonitorView extends BorderPane {
    private final MonitorViewModel vm;
    private final TabPane tabs = new TabPane();
    private final Map<String, InstanceTab> byKey = new HashMap<>();
    private final ListView<String> queues = new ListView<>();
    private final TableView<Map.Entry<String, Object>> vars = new TableView<>();
    private final ComboBox<String> transition = new ComboBox<>();
    private final TextArea why = new TextArea();
    private final InspectorTable inspector = new InspectorTable();

    public MonitorView(MonitorViewModel vm) {
        this.vm = vm;
        setId("monitor");
        TextField address = new TextField();
        address.setId("monitor-address");
        address.setPromptText("host:port");
        address.textProperty().bindBidirectional(vm.settings().addressProperty());
        TextField name = new TextField();
        name.setId("monitor-name");
        name.textProperty().bindBidirectional(vm.settings().nameProperty());
        PasswordField token = new PasswordField();
        token.setId("monitor-token");
        token.setPromptText("token (optional)");
        token.textProperty().bindBidirectional(vm.settings().tokenProperty());
        Button connect = new Button("Connect");
        connect.setId("monitor-connect");
        connect.setOnAction(e -> vm.connectWithSettings());
        Label status = new Label();
        status.setId("monitor-status");
        status.textProperty().bind(vm.statusProperty());
        setTop(new VBox(new ToolBar(new Label("Broker"), address, new Label("as"), name, token, connect), status));

        tabs.setId("monitor-tabs");
        queues.setId("monitor-queues");
        vars.setId("monitor-vars");
        TableColumn<Map.Entry<String, Object>, String> k = new TableColumn<>("variable");
        k.setCellValueFactory(c -> new ReadOnlyStringWrapper(c.getValue().getKey()));
        TableColumn<Map.Entry<String, Object>, String> v = new TableColumn<>("value");
        v.setCellValueFactory(c -> new ReadOnlyStringWrapper(String.valueOf(c.getValue().getValue())));
        vars.getColumns().add(k);
        vars.getColumns().add(v);
        transition.setId("monitor-why-transition");
        transition.setPromptText("transition");
        transition.setOnAction(e -> {
            current().ifPresent(i -> vm.refresh(i.dispatcher())); // timers and queue as they are now
            explain();
        });
        why.setId("monitor-why");
        why.setEditable(false);
        why.setWrapText(true);
        VBox right = new VBox(4, new Label("Queues (serial / suspended / queued)"), queues, new Label("Variables"), vars,
                new Label("Why isn't it firing?"), transition, why, new Label("Last messages it waits for"), inspector);
        VBox.setVgrow(vars, Priority.ALWAYS);
        SplitPane center = new SplitPane(tabs, right);
        center.setOrientation(Orientation.HORIZONTAL);
        center.setDividerPositions(0.68);
        setCenter(center);
        setBottom(new OperatorBar(vm, this::current));

        vm.instances().addListener((ListChangeListener<MonitoredInstance>) c -> refresh());
        vm.queues().addListener((MapChangeListener<String, DispatcherQueue>) c -> refreshQueues());
        tabs.getSelectionModel().selectedItemProperty().addListener((o, a, t) -> selected());
    }

    private void refresh() {
        Set<String> present = new HashSet<>();
        vm.instances().stream().sorted(java.util.Comparator.comparing(MonitoredInstance::dispatcher)).forEach(i -> {
            present.add(i.key());
            InstanceTab t = byKey.computeIfAbsent(i.key(), key -> {
                InstanceTab nt = new InstanceTab(i.key());
                tabs.getTabs().add(nt.tab);
                return nt;
            });
            t.show(i);
        });
        byKey.entrySet().removeIf(e -> {
            if (!present.contains(e.getKey())) {
                tabs.getTabs().remove(e.getValue().tab);
                return true;
            }
            return false;
        });
        selected();
    }

    private void refreshQueues() {
        queues.getItems().setAll(vm.queues().values().stream().sorted(java.util.Comparator.comparing(DispatcherQueue::dispatcher))
                .map(q -> q.dispatcher() + ": serial " + (q.serial().isEmpty() ? "-" : q.serial()) + " / suspended "
                        + q.suspended() + " / queued " + q.queued()).toList());
    }

    private Optional<MonitoredInstance> current() {
        Tab t = tabs.getSelectionModel().getSelectedItem();
        return t == null ? Optional.empty() : vm.instances().stream().filter(i -> i.key().equals(t.getUserData())).findFirst();
    }

    private void selected() {
        Optional<MonitoredInstance> i = current();
        vars.setItems(FXCollections.observableArrayList(i.map(x -> x.vars().entrySet().stream().toList())
                .orElse(java.util.List.of())));
        java.util.List<String> ts = i.flatMap(x -> vm.net(x.hash())).map(n -> n.transitions().stream().map(Transition::id)
                .toList()).orElse(java.util.List.of());
        if (!ts.equals(transition.getItems())) {
            transition.getItems().setAll(ts);
        }
        explain();
    }

    private void explain() {
        String t = transition.getValue();
        Optional<MonitoredInstance> i = current();
        why.setText(t == null ? "" : i.map(x -> vm.whyNotFiring(x, t)).orElse(""));
        inspector.show(t == null ? java.util.List.of()
                : i.flatMap(vm::why).map(w -> w.awaited(t)).orElse(java.util.List.of()));
    }

    private final class InstanceTab {
        final Tab tab = new Tab();
        final Label info = new Label();
        final MarkedNetPane net = new MarkedNetPane();

        InstanceTab(String key) {
            tab.setClosable(false);
            tab.setUserData(key);
            info.setWrapText(true);
            VBox.setVgrow(net, Priority.ALWAYS);
            tab.setContent(new VBox(4, info, net));
        }

        void show(MonitoredInstance i) {
            tab.setId("monitor-tab-" + i.id());
            tab.setText(i.dispatcher() + " " + i.id() + " (" + i.net() + ")");
            info.setText("State: " + i.state() + "   owner: " + i.owner() + "   priority: " + i.priority() + "   marking: "
                    + i.marking() + i.lastFired().map(t -> "   fired: " + t).orElse(""));
            if (!net.hasNet()) {
                vm.net(i.hash()).ifPresent((PetriNet n) -> net.setNet(n));
            }
            net.show(i.marking(), i.lastFired().orElse(""));
        }
    }
}
