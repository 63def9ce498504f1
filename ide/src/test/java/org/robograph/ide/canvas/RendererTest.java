package org.robograph.ide.canvas;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.robograph.ide.editor.document.ArcEdge;
import org.robograph.ide.editor.document.Edits;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.PlaceNode;
import org.robograph.ide.editor.document.TransitionNode;
import org.robograph.ide.editor.document.UndoStack;
import org.robograph.nets.model.ArcKind;

class RendererTest {

    /** Counts calls; draws nothing. */
    static final class CountingSurface implements DrawingSurface {
        int circles;
        int rects;
        int polygons;
        int texts;
        final List<Ink> strokes = new ArrayList<>();

        @Override public void clear(double w, double h) { }
        @Override public void stroke(Ink ink, double lw, boolean dashed) { strokes.add(ink); }
        @Override public void fill(Ink ink) { }
        @Override public void line(double x1, double y1, double x2, double y2) { }
        @Override public void strokeCircle(double cx, double cy, double r) { circles++; }
        @Override public void fillCircle(double cx, double cy, double r) { circles++; }
        @Override public void strokeRect(double x, double y, double w, double h) { rects++; }
        @Override public void fillRect(double x, double y, double w, double h) { rects++; }
        @Override public void fillPolygon(double[] xs, double[] ys, int n) { polygons++; }
        @Override public void text(String text, double x, double y, double size) { texts++; }
    }

    static NetDocument grid(int n) {
        NetDocument doc = new NetDocument("BIG");
        List<NetNode> nodes = new ArrayList<>();
        List<ArcEdge> arcs = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            double x = 60 + (i % 25) * 100;
            double y = 60 + (i / 25) * 120;
            nodes.add(PlaceNode.at("p" + i, x, y));
            nodes.add(TransitionNode.at("t" + i, x, y + 60));
            arcs.add(ArcEdge.of("p" + i, "t" + i, ArcKind.NORMAL));
            arcs.add(ArcEdge.of("t" + i, "p" + ((i + 1) % n), ArcKind.NORMAL));
        }
        new UndoStack(doc).execute(Edits.add("grid", nodes, arcs));
        return doc;
    }

    @Test
    void onlyVisibleElementsAreDrawn() {
        NetDocument doc = grid(500);
        Viewport vp = new Viewport();
        NetRenderer r = new NetRenderer();
        r.draw(doc, vp, 800, 600, new RenderOverlay(), new CountingSurface());
        assertThat(r.drawnNodes()).isBetween(40, 200);
        vp.fit(0, 0, 2600, 2500, 800, 600);
        r.draw(doc, vp, 800, 600, new RenderOverlay(), new CountingSurface());
        assertThat(r.drawnNodes()).isEqualTo(1000);
    }

    @Test
    void inhibitorArcEndsInACircleAndReadArcIsDashedWithoutFilledHead() {
        NetDocument doc = new NetDocument("N");
        new UndoStack(doc).execute(Edits.add("s", List.of(PlaceNode.at("p", 100, 100), TransitionNode.at("t", 100, 200),
                PlaceNode.at("q", 300, 100)), List.of(ArcEdge.of("p", "t", ArcKind.INHIBITOR),
                ArcEdge.of("q", "t", ArcKind.READ))));
        CountingSurface s = new CountingSurface();
        RenderOverlay o = new RenderOverlay();
        o.showGrid = false;
        new NetRenderer().draw(doc, new Viewport(), 800, 600, o, s);
        assertThat(s.polygons).as("no filled arrowhead").isZero();
        assertThat(s.strokes).contains(Ink.INHIBITOR_ARC, Ink.READ_ARC);
        assertThat(s.circles).as("2 places x (fill + outline) + inhibitor head (fill + outline)").isEqualTo(6);
    }

    @Test
    void benchHitTestingAndRecordingAt500Plus500() {
        NetDocument doc = grid(500);
        Viewport vp = new Viewport();
        vp.fit(0, 0, 2600, 2500, 1200, 800);
        NetRenderer r = new NetRenderer();
        HitTester h = new HitTester();
        CountingSurface s = new CountingSurface();
        RenderOverlay o = new RenderOverlay();
        for (int i = 0; i < 50; i++) {
            r.draw(doc, vp, 1200, 800, o, s);
            h.hit(doc, 1000 + i, 700, 3);
        }
        long t0 = System.nanoTime();
        for (int i = 0; i < 100; i++) {
            r.draw(doc, vp, 1200, 800, o, s);
        }
        double drawMs = (System.nanoTime() - t0) / 1e6 / 100;
        long t1 = System.nanoTime();
        for (int i = 0; i < 1000; i++) {
            h.hit(doc, 60 + i % 2500, 60 + i % 2400, 3);
        }
        double hitUs = (System.nanoTime() - t1) / 1e3 / 1000;
        System.out.printf("[bench 500+500, no toolkit] renderer pass (all visible) %.3f ms, hit test %.1f us%n",
                drawMs, hitUs);
        assertThat(drawMs).isLessThan(16);
        assertThat(hitUs).isLessThan(2000);
    }

    @Test
    void playedMarkingIsDrawnInsteadOfTheDocumentMarksAndTheFiredTransitionIsOutlined() {
        NetDocument doc = new NetDocument("PLAY");
        PlaceNode a = PlaceNode.at("a", 60, 60).withMarked(true);
        new UndoStack(doc).execute(Edits.add("two", List.of(a, PlaceNode.at("b", 160, 60),
                TransitionNode.at("t", 110, 120)), List.of()));
        RenderOverlay overlay = new RenderOverlay();
        overlay.showGrid = false;
        overlay.playedMarkingActive = true;
        overlay.playedMarking.add("b");
        overlay.firedTransition = "t";
        SvgSurface svg = new SvgSurface();

        new NetRenderer().draw(doc, new Viewport(), 400, 300, overlay, svg);

        assertThat(svg.document()).contains(Ink.PLAYED_MARK.hex()).contains(Ink.HIGHLIGHT.hex())
                .doesNotContain(Ink.MARK.hex());
    }
}
