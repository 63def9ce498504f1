package org.robograph.ide.editor.analysis;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.concurrent.Executor;
import org.junit.jupiter.api.Test;
import org.robograph.ide.editor.NetCanvasViewModel;
import org.robograph.ide.editor.analysis.AnalysisProblem.Kind;
import org.robograph.ide.editor.document.ElementKey;
import org.robograph.nets.analysis.Limits;
import org.robograph.nets.analysis.ScalableNets;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;

class AnalysisViewModelTest {
    final NetCanvasViewModel canvas = new NetCanvasViewModel();
    PetriNet net = TypicalNets.stuck();

    AnalysisViewModel analysis(Executor background, Executor ui) {
        return new AnalysisViewModel(() -> net, canvas, NetLibrary.builtIn()::find, background, ui);
    }

    AnalysisViewModel analysis() {
        return analysis(Runnable::run, Runnable::run);
    }

    static AnalysisProblem only(AnalysisViewModel vm, Kind kind) {
        List<AnalysisProblem> found = vm.problems().stream().filter(p -> p.kind() == kind).toList();
        assertThat(found).hasSize(1);
        return found.get(0);
    }

    @Test
    void deadlockIsListedWithItsShortestSequence() {
        AnalysisViewModel vm = analysis();

        vm.analyze();

        AnalysisProblem d = only(vm, Kind.DEADLOCK);
        assertThat(d.sequence()).containsExactly("t1", "t2");
        assertThat(d.elements()).contains(ElementKey.place("c"));
        assertThat(d.title()).contains("Deadlock").contains("t1").contains("t2");
        assertThat(vm.problems()).extracting(AnalysisProblem::kind).contains(Kind.NO_PROPER_ENDING);
        assertThat(vm.summaryProperty().get()).contains("complete").contains("problem");
    }

    @Test
    void deadlockSequenceReplaysToTheDeadMarking() {
        AnalysisViewModel vm = analysis();
        vm.analyze();
        AnalysisProblem d = only(vm, Kind.DEADLOCK);

        vm.select(d);
        vm.player().last();

        assertThat(vm.player().currentMarking()).isEqualTo(d.marking().keySet());
        assertThat(canvas.playedMarking()).contains(Set.of("c"));
    }

    @Test
    void selectingAProblemHighlightsItsElementsAndStartsAtTheInitialMarking() {
        AnalysisViewModel vm = analysis();
        vm.analyze();

        vm.select(only(vm, Kind.DEADLOCK));

        assertThat(canvas.highlighted()).contains(ElementKey.place("c"));
        assertThat(canvas.playedMarking()).contains(Set.of("a"));
        assertThat(vm.player().positionTextProperty().get()).isEqualTo("Initial marking (0 / 2)");
    }

    @Test
    void playingDoesNotEditTheDocumentMarks() {
        AnalysisViewModel vm = analysis();
        vm.analyze();
        vm.select(only(vm, Kind.DEADLOCK));
        vm.player().last();

        vm.select(null);

        assertThat(net.place("a").orElseThrow().marked()).isTrue();
        assertThat(canvas.playedMarking()).isEmpty();
        assertThat(canvas.highlighted()).isEmpty();
    }

    @Test
    void libraryNetGoPointHasNoProblem() {
        net = NetLibrary.builtIn().find("GO_POINT").orElseThrow();
        AnalysisViewModel vm = analysis();

        vm.analyze();

        assertThat(vm.problems()).filteredOn(p -> p.severity() == AnalysisProblem.Severity.PROBLEM).isEmpty();
        assertThat(vm.summaryProperty().get()).contains("no problem found");
    }

    @Test
    void incompleteExplorationSaysSo() {
        net = ScalableNets.philosophers(6);
        AnalysisViewModel vm = analysis();
        vm.limitsProperty().set(new Limits(50, 1 << 20));

        vm.analyze();

        assertThat(vm.problems().get(0).kind()).isEqualTo(Kind.INCOMPLETE);
        assertThat(vm.problems().get(0).title()).contains("incomplete").contains("more problems may exist");
        assertThat(vm.summaryProperty().get()).contains("INCOMPLETE");
        assertThat(vm.report().orElseThrow().complete()).isFalse();
    }

    @Test
    void everyReportStatesTheAbstraction() {
        AnalysisViewModel vm = analysis();
        assertThat(vm.abstractionProperty().get()).contains("nondeterministic choice");

        vm.analyze();

        assertThat(vm.abstractionProperty().get()).contains("guards and triggers are abstracted as nondeterministic");
    }

    @Test
    void deadTransitionIsListedWithTheTransition() {
        net = org.robograph.nets.xml.NetReader.read(TypicalNets.STUCK_XML
                .replace("<place id=\"a\" name=\"A\" marked=\"true\"", "<place id=\"a\" name=\"A\"")
                .replace("<place id=\"b\" name=\"B\"", "<place id=\"b\" name=\"B\" marked=\"true\""), "STUCK");
        AnalysisViewModel vm = analysis();

        vm.analyze();

        AnalysisProblem dead = only(vm, Kind.DEAD_TRANSITION);
        assertThat(dead.elements()).containsExactly(ElementKey.transition("t1"));
        assertThat(dead.hasWitness()).isFalse();
    }

    @Test
    void analysisRunsOnTheBackgroundExecutorAndAppliesOnTheUiExecutor() {
        List<Runnable> background = new ArrayList<>();
        List<Runnable> ui = new ArrayList<>();
        AnalysisViewModel vm = analysis(background::add, ui::add);

        vm.analyze();
        assertThat(vm.runningProperty().get()).isTrue();
        background.remove(0).run();
        assertThat(vm.problems()).isEmpty();
        ui.remove(0).run();

        assertThat(vm.runningProperty().get()).isFalse();
        assertThat(vm.problems()).extracting(AnalysisProblem::kind).contains(Kind.DEADLOCK);
    }

    @Test
    void editingAfterAnalysisClearsTheOverlayAndFlagsTheListStale() {
        AnalysisViewModel vm = analysis();
        vm.analyze();
        vm.select(only(vm, Kind.DEADLOCK));

        vm.documentChanged();

        assertThat(vm.staleProperty().get()).isTrue();
        assertThat(canvas.playedMarking()).isEmpty();
        assertThat(vm.problems()).isNotEmpty();
        assertThat(vm.summaryProperty().get()).contains("analyse again");
    }

    @Test
    void invalidNetIsReportedNotThrown() {
        net = new PetriNet("BROKEN", Optional.empty(), List.of(), List.of(), List.of(), List.of(),
                List.of(new org.robograph.nets.model.Arc(Optional.empty(), "x", "y", org.robograph.nets.model.ArcKind.NORMAL,
                        List.of())));
        AnalysisViewModel vm = analysis();

        vm.analyze();

        assertThat(vm.problems()).extracting(AnalysisProblem::kind).containsExactly(Kind.FAILED);
    }

    @Test
    void supersededRunListsNothingButStillReportsToItsCaller() {
        List<Runnable> background = new ArrayList<>();
        List<Runnable> ui = new ArrayList<>();
        AnalysisViewModel vm = analysis(background::add, ui::add);
        List<List<AnalysisProblem>> handed = new ArrayList<>();
        vm.analyze(AnalysisViewModel.SAVE_LIMITS, handed::add);
        net = NetLibrary.builtIn().find("GO_POINT").orElseThrow();
        vm.analyze();

        background.forEach(Runnable::run);
        ui.get(0).run();

        assertThat(handed).hasSize(1);
        assertThat(handed.get(0)).extracting(AnalysisProblem::kind).contains(Kind.DEADLOCK);
        assertThat(vm.problems()).isEmpty();
        ui.get(1).run();
        assertThat(vm.problems()).extracting(AnalysisProblem::kind).doesNotContain(Kind.DEADLOCK);
    }

    @Test
    void stopEndsARunningAnalysisWithWhatItFoundSoFar() {
        net = ScalableNets.tokenRing(16); // 1,048,576 markings
        List<Runnable> background = new ArrayList<>();
        AnalysisViewModel vm = analysis(background::add, Runnable::run);
        vm.limitsProperty().set(new Limits(10_000_000, 1L << 30));
        vm.analyze();
        assertThat(vm.runningProperty().get()).isTrue();

        vm.stop();
        assertThat(vm.summaryProperty().get()).endsWith("stopping...");
        background.get(0).run();

        assertThat(vm.runningProperty().get()).isFalse();
        var r = vm.report().orElseThrow();
        assertThat(r.cancelled()).isTrue();
        assertThat(r.states()).isGreaterThan(0).isLessThan(1L << 20);
        assertThat(vm.summaryProperty().get()).contains("INCOMPLETE (cancelled)");
    }

    @Test
    void stopReachesOnlyTheRunItWasMeantFor() {
        List<Runnable> background = new ArrayList<>();
        AnalysisViewModel vm = analysis(background::add, Runnable::run);
        vm.stop(); // nothing running: nothing to stop
        vm.analyze();
        background.get(0).run();

        assertThat(vm.report().orElseThrow().complete()).isTrue();
    }
}
