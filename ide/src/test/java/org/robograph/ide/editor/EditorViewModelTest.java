package org.robograph.ide.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.Expr;
import org.robograph.nets.xml.NetWriter;

class EditorViewModelTest {
    @TempDir
    Path dir;
    final StubPrompts prompts = new StubPrompts();

    EditorViewModel editor() {
        return new EditorViewModel(MessageCatalog.builtIn(), NetLibrary.builtIn(), prompts,
                new RecentFiles(dir.resolve("home/recent-files.txt")));
    }

    Path libraryFile(String name) throws Exception {
        Path p = dir.resolve(name.toLowerCase() + ".net.xml");
        Files.writeString(p, NetLibrary.builtIn().xml(name).orElseThrow());
        return p;
    }

    @Test
    void savedFileIsTheCanonicalXml() throws Exception {
        EditorViewModel e = editor();
        Path src = libraryFile("GO_POINT");
        assertThat(e.open(src)).isTrue();
        Path out = dir.resolve("copy.net.xml");

        assertThat(e.saveAs(out)).isTrue();

        assertThat(Files.readString(out)).isEqualTo(NetWriter.write(NetLibrary.builtIn().find("GO_POINT").orElseThrow()));
        assertThat(e.dirtyProperty().get()).isFalse();
        assertThat(e.recent()).first().isEqualTo(out.toAbsolutePath());
    }

    @Test
    void recentFilesSurviveARestart() throws Exception {
        EditorViewModel e = editor();
        e.open(libraryFile("PATROL"));
        e.open(libraryFile("SHOW_POINT"));
        assertThat(editor().recent()).extracting(p -> p.getFileName().toString())
                .containsExactly("show_point.net.xml", "patrol.net.xml");
    }

    @Test
    void unsavedChangesGuardCanCancelOpening() throws Exception {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.PLACE, 100, 100);
        prompts.answer = EditorPrompts.Unsaved.CANCEL;

        assertThat(e.open(libraryFile("GO_POINT"))).isFalse();
        assertThat(prompts.unsavedAsked).isEqualTo(1);
        assertThat(e.document().places()).hasSize(1);
        assertThat(e.dirtyProperty().get()).isTrue();
    }

    @Test
    void unsavedChangesGuardCanSaveFirst() throws Exception {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.PLACE, 100, 100);
        prompts.answer = EditorPrompts.Unsaved.SAVE;
        prompts.toSave = dir.resolve("first.net.xml");

        assertThat(e.newNet()).isTrue();
        assertThat(Files.readString(prompts.toSave)).contains("<place id=\"p1\"");
        assertThat(e.document().places()).isEmpty();
    }

    @Test
    void brokenFileIsReportedNotOpened() throws Exception {
        Path bad = dir.resolve("bad.net.xml");
        Files.writeString(bad, "<net xmlns=\"urn:robograph:net:1\" name=\"X\"><bogus/></net>");
        EditorViewModel e = editor();
        assertThat(e.open(bad)).isFalse();
        assertThat(prompts.errors).singleElement().asString().contains("bad.net.xml");
    }

    @Test
    void clickingAProblemSelectsItsElement() {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.PLACE, 100, 100);
        e.canvas().createNode(Tool.PLACE, 100, 200);
        assertThat(e.canvas().connect("p1", "p2", org.robograph.nets.model.ArcKind.NORMAL)).isFalse();
        e.canvas().createNode(Tool.TRANSITION, 100, 150);
        e.properties().guardProperty().set("vars.nope");
        e.properties().commitGuard();
        ProblemRow row = e.problems().rows().stream().filter(r -> r.message().contains("nope")).findFirst()
                .orElseThrow();
        e.canvas().select(ElementKey.place("p1"));

        assertThat(e.problems().choose(row)).isTrue();

        assertThat(e.canvas().selection()).containsExactly(ElementKey.transition("t1"));
        assertThat(e.canvas().overlay().problems).contains(ElementKey.transition("t1"));
    }

    @Test
    void guardIsCheckedAsItIsTypedAgainstTheTriggerMessage() {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.TRANSITION, 100, 100);
        PropertiesViewModel p = e.properties();
        p.triggerKindProperty().set(PropertiesViewModel.TriggerKind.MESSAGE);
        p.triggerNameProperty().set("navigator_plan");

        p.guardProperty().set("msg.ok &&");
        assertThat(p.guardProblemProperty().get()).startsWith("column ");
        p.guardProperty().set("msg.okay");
        assertThat(p.guardProblemProperty().get()).contains("has no field 'okay'");
        p.guardProperty().set("msg.ok && params.x > 0");
        assertThat(p.guardProblemProperty().get()).contains("undeclared parameter 'x'");
        p.guardProperty().set("msg.ok");
        assertThat(p.guardProblemProperty().get()).isEmpty();
    }

    @Test
    void publishFormHasARowPerSchemaFieldAndChecksEach() {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.PLACE, 100, 100);
        PropertiesViewModel p = e.properties();
        p.newAction(ActionKind.PUBLISH);
        ActionFormViewModel form = p.actionForm();
        form.chooseTarget("set_goal");

        assertThat(form.rows()).extracting(ExpressionRow::name).containsExactly("to", "x", "y");
        assertThat(form.isValid()).as("x and y are required").isFalse();
        form.rows().get(1).valueProperty().set("params.x");
        assertThat(form.rows().get(1).problemProperty().get()).contains("undeclared parameter 'x'");
        form.rows().get(1).valueProperty().set("1 +");
        assertThat(form.rows().get(1).problemProperty().get()).startsWith("column");
        form.rows().get(1).valueProperty().set("1.5");
        form.rows().get(2).valueProperty().set("2");

        assertThat(p.applyAction()).isTrue();
        assertThat(e.document().places().get(0).actions()).singleElement().asString().contains("set_goal");
        e.undo();
        assertThat(e.document().places().get(0).actions()).isEmpty();
    }

    @Test
    void runFormShowsTheLibraryNetsParameters() {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.PLACE, 100, 100);
        e.properties().newAction(ActionKind.RUN);
        ActionFormViewModel form = e.properties().actionForm();
        form.chooseTarget("GO_POINT");
        assertThat(form.rows()).extracting(ExpressionRow::name).containsExactly("id", "to", "priority", "x", "y",
                "timeout");
        assertThat(form.rows()).filteredOn(ExpressionRow::required).extracting(ExpressionRow::name)
                .containsExactly("x", "y");
    }

    @Test
    void svgExportDrawsEveryNode() throws Exception {
        EditorViewModel e = editor();
        e.open(libraryFile("GO_POINT"));
        String svg = e.exportSvg();
        assertThat(svg).startsWith("<?xml").contains("<svg").endsWith("</svg>\n");
        assertThat(svg.split("<circle", -1)).hasSizeGreaterThanOrEqualTo(3 + 1);
        assertThat(svg).contains(">Set Goal</text>").contains("#d62828");
    }

    @Test
    void netPanelEditsParametersInOneUndoableStep() {
        EditorViewModel e = editor();
        NetPropertiesViewModel n = e.netProperties();
        n.nameProperty().set("GO");
        n.addParameter();
        n.parameters().get(0).nameProperty().set("x");
        n.addVariable();
        n.variables().get(0).expressionProperty().set("'none'");
        assertThat(n.apply()).isTrue();
        assertThat(e.document().header().parameters()).singleElement().extracting(pp -> pp.name()).isEqualTo("x");
        assertThat(e.document().header().variables().get(0).initial()).contains(Expr.of("'none'"));
        e.undo();
        assertThat(e.document().header().name()).isEqualTo("NEW_NET");
        assertThat(n.parameters()).isEmpty();
        assertThat(Optional.of(e.undoTextProperty().get())).contains("Undo");
    }

    @Test
    void changingAnIdKeepsTheElementSelected() {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.PLACE, 100, 100);
        e.properties().idProperty().set("start");
        assertThat(e.properties().commitId()).isTrue();
        assertThat(e.canvas().selection()).containsExactly(ElementKey.place("start"));
        assertThat(e.properties().kindProperty().get()).isEqualTo(PropertiesViewModel.Kind.PLACE);
        e.undo();
        assertThat(e.document().node("p1")).isPresent();
    }

    @Test
    void takenIdIsRefused() {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.PLACE, 100, 100);
        e.canvas().createNode(Tool.PLACE, 200, 100);
        e.properties().idProperty().set("p1");
        assertThat(e.properties().commitId()).isFalse();
        assertThat(e.properties().idProblemProperty().get()).contains("taken");
    }

    @Test
    void placeActionsAreNotCheckedAgainstTheLastTransitionsMessage() {
        EditorViewModel e = editor();
        e.canvas().createNode(Tool.TRANSITION, 100, 100);
        e.properties().triggerKindProperty().set(PropertiesViewModel.TriggerKind.MESSAGE);
        e.properties().triggerNameProperty().set("navigator_plan");
        e.properties().commitTrigger();
        e.canvas().createNode(Tool.PLACE, 100, 200);
        e.properties().newAction(ActionKind.LOG);
        e.properties().actionForm().rows().get(0).valueProperty().set("msg.anything");
        assertThat(e.properties().actionForm().rows().get(0).problemProperty().get()).doesNotContain("has no field");
    }

    @Test
    void saveRunsTheBoundedAnalysisAndWarnsWithoutRefusing() throws Exception {
        EditorViewModel e = editor();
        e.openNet(org.robograph.ide.editor.analysis.TypicalNets.stuck());
        Path out = dir.resolve("stuck.net.xml");

        assertThat(e.saveAs(out)).isTrue();

        assertThat(Files.readString(out)).contains("name=\"STUCK\"");
        assertThat(e.dirtyProperty().get()).isFalse();
        assertThat(e.problems().rows()).filteredOn(r -> r.severity() == ProblemRow.Severity.WARNING)
                .extracting(ProblemRow::message).anyMatch(m -> m.startsWith("analysis at save: Deadlock"));
        assertThat(e.analysis().report().orElseThrow().states())
                .isLessThanOrEqualTo(org.robograph.ide.editor.analysis.AnalysisViewModel.SAVE_LIMITS.maxStates());
        assertThat(e.saveCheckProperty().get()).contains("warns");
    }

    @Test
    void saveOfACleanNetLeavesNoWarning() throws Exception {
        EditorViewModel e = editor();
        e.open(libraryFile("GO_POINT"));

        assertThat(e.saveAs(dir.resolve("go.net.xml"))).isTrue();

        assertThat(e.problems().analysisWarnings()).isEmpty();
        assertThat(e.saveCheckProperty().get()).contains("no problem");
    }
}
