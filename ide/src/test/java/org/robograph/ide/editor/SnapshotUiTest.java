package org.robograph.ide.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import javafx.scene.Scene;
import javafx.scene.image.PixelFormat;
import javafx.scene.image.WritableImage;
import javafx.stage.Stage;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;
import org.robograph.ide.app.MainView;
import org.robograph.ide.app.MainViewModel;
import org.robograph.ide.app.Mode;
import org.robograph.ide.app.StartOptions;
import org.robograph.ide.canvas.PngEncoder;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.PetriNetBuilder;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.Transition;
import org.testfx.api.FxRobot;
import org.testfx.framework.junit5.ApplicationExtension;
import org.testfx.framework.junit5.Start;

/** Renders the editor (and the placeholders) to PNG in target/snapshots and checks they are not blank. */
@Tag("ui")
@ExtendWith(ApplicationExtension.class)
class SnapshotUiTest {
    static final Path SNAPSHOTS = Path.of("target", "snapshots");
    EditorViewModel editor;
    MainViewModel main;
    MainView view;
    Scene scene;

    @Start
    void start(Stage stage) throws Exception {
        editor = new EditorViewModel(MessageCatalog.builtIn(), NetLibrary.builtIn(), new StubPrompts(),
                new RecentFiles(Files.createTempDirectory("rg-recent").resolve("recent.txt")));
        main = new MainViewModel(editor, StartOptions.none());
        view = new MainView(main);
        scene = new Scene(view, 1000, 640);
        stage.setScene(scene);
        stage.show();
    }

    static double variance(int[] argb) {
        double sum = 0;
        double sq = 0;
        for (int p : argb) {
            double l = 0.3 * ((p >> 16) & 0xFF) + 0.59 * ((p >> 8) & 0xFF) + 0.11 * (p & 0xFF);
            sum += l;
            sq += l * l;
        }
        double mean = sum / argb.length;
        return sq / argb.length - mean * mean;
    }

    static int[] pixels(WritableImage img) {
        int w = (int) img.getWidth();
        int h = (int) img.getHeight();
        int[] argb = new int[w * h];
        img.getPixelReader().getPixels(0, 0, w, h, PixelFormat.getIntArgbInstance(), argb, 0, w);
        return argb;
    }

    double snapshot(FxRobot robot, String name) throws Exception {
        WritableImage[] img = new WritableImage[1];
        robot.interact(() -> img[0] = scene.snapshot(null));
        int[] argb = pixels(img[0]);
        Files.createDirectories(SNAPSHOTS);
        Files.write(SNAPSHOTS.resolve(name + ".png"), PngEncoder.encode(argb, (int) img[0].getWidth(),
                (int) img[0].getHeight()));
        return variance(argb);
    }

    @Test
    void analysisPanelPlayingADeadlockIsNotBlank(FxRobot robot) throws Exception {
        robot.interact(() -> editor.openNet(org.robograph.ide.editor.analysis.TypicalNets.stuck()));
        robot.clickOn("#analyze");
        robot.interact(() -> {
            editor.analysis().select(editor.analysis().problems().stream()
                    .filter(p -> p.kind() == org.robograph.ide.editor.analysis.AnalysisProblem.Kind.DEADLOCK)
                    .findFirst().orElseThrow());
            editor.analysis().player().forward();
            view.editorView().canvasView().redraw();
        });

        assertThat(snapshot(robot, "editor-analysis")).isGreaterThan(100);
    }

    @Test
    void editorWithALibraryNetIsNotBlank(FxRobot robot) throws Exception {
        robot.interact(() -> editor.openNet(NetLibrary.builtIn().find("GO_POINT").orElseThrow()));
        robot.interact(() -> editor.canvas().fit(view.editorView().canvasView().getWidth(),
                view.editorView().canvasView().getHeight()));
        robot.interact(() -> view.editorView().canvasView().redraw());

        assertThat(snapshot(robot, "editor-go-point")).isGreaterThan(100);
        byte[][] canvasPng = new byte[1][];
        robot.interact(() -> canvasPng[0] = view.editorView().snapshotPng());
        Files.write(SNAPSHOTS.resolve("canvas-go-point.png"), canvasPng[0]);
        assertThat(canvasPng[0]).startsWith(0x89, 'P', 'N', 'G');
        Files.writeString(SNAPSHOTS.resolve("go-point.svg"), editor.exportSvg());
        robot.interact(() -> {
            editor.canvas().select(org.robograph.ide.editor.document.ElementKey.place("set_goal"));
            editor.properties().editAction(0);
        });
        assertThat(snapshot(robot, "editor-properties")).isGreaterThan(100);
    }

    @Test
    void placeholdersAreRenderedToo(FxRobot robot) throws Exception {
        robot.interact(() -> main.modeProperty().set(Mode.MONITOR));
        assertThat(snapshot(robot, "monitor-disconnected")).isGreaterThan(1);
        robot.interact(() -> main.modeProperty().set(Mode.PLAY_LOGGER));
        assertThat(snapshot(robot, "play-logger-empty")).isGreaterThan(1);
    }

    /** A generated net of {@code n} places and {@code n} transitions in a grid, each joined to its neighbours. */
    static PetriNet big(int n) {
        PetriNetBuilder b = PetriNet.builder("BIG");
        int cols = 25;
        for (int i = 0; i < n; i++) {
            double x = 60 + (i % cols) * 100;
            double y = 60 + (i / cols) * 120;
            b.place(new Place("p" + i, "Place " + i, i == 0, i == n - 1, java.util.Optional.of(new Position(x, y)),
                    List.of(org.robograph.nets.model.Action.Publish.of("say_text"))));
            b.transition(new Transition("t" + i, "T " + i, java.util.Optional.of(new Position(x, y + 60)), 0,
                    java.util.Optional.of(org.robograph.nets.model.Trigger.OnMessage.of("say_done")),
                    java.util.Optional.of(org.robograph.nets.model.Expr.of("vars.k > " + i)), List.of()));
        }
        for (int i = 0; i < n; i++) {
            b.arc("p" + i, "t" + i);
            b.arc("t" + i, "p" + ((i + 1) % n));
        }
        b.variable(org.robograph.nets.model.Variable.of("k", org.robograph.nets.model.ValueType.NUMBER, "0"));
        return b.build();
    }

    @Test
    void redrawOf500PlacesAnd500TransitionsIsFast(FxRobot robot) throws Exception {
        robot.interact(() -> editor.openNet(big(500)));
        NetCanvasView canvas = view.editorView().canvasView();
        List<String> report = new ArrayList<>();
        for (String zoom : List.of("fit", "1:1")) {
            robot.interact(() -> {
                if (zoom.equals("fit")) {
                    editor.canvas().fit(canvas.getWidth(), canvas.getHeight());
                } else {
                    editor.canvas().viewport().set(1, 0, 0);
                }
            });
            long[] record = new long[20];
            long[] rendered = new long[20];
            for (int i = 0; i < record.length; i++) {
                int frame = i;
                robot.interact(() -> {
                    editor.canvas().viewport().panBy(frame % 2 == 0 ? 3 : -3, 0);
                    long t0 = System.nanoTime();
                    canvas.redraw();
                    record[frame] = canvas.lastDrawNanos();
                    canvas.canvas().snapshot(null, null);
                    rendered[frame] = System.nanoTime() - t0;
                });
            }
            Arrays.sort(record);
            Arrays.sort(rendered);
            int drawn = canvas.renderer().drawnNodes();
            report.add(String.format("%s zoom %.2f: %d nodes drawn, record median %.2f ms, record+rasterise median "
                            + "%.2f ms (p85 %.2f ms)", zoom, editor.canvas().viewport().scale(), drawn,
                    record[10] / 1e6, rendered[10] / 1e6, rendered[17] / 1e6));
            assertThat(record[10] / 1e6).as("recording a frame of 500+500 at " + zoom).isLessThan(50);
        }
        report.forEach(r -> System.out.println("[bench 500+500] " + r));
        Files.createDirectories(SNAPSHOTS);
        Files.write(SNAPSHOTS.resolve("bench-500x500.txt"), report);
        assertThat(snapshot(robot, "editor-500x500")).isGreaterThan(10);
    }
}
