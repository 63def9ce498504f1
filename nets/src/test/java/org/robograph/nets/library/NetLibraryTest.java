package org.robograph.nets.library;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Transition;
import org.robograph.nets.xml.SourceProblem;

class NetLibraryTest {
    @TempDir
    Path dir;

    private static String net(String name, String placeId) {
        return "<net xmlns=\"urn:robograph:net:1\" name=\"" + name + "\"><places><place id=\"" + placeId
                + "\" marked=\"true\"/></places></net>\n";
    }

    @Test
    void builtInLibraryHasTheStandardTasks() {
        assertThat(NetLibrary.builtIn().names())
                .containsExactly("DOCK", "GO_POINT", "GO_POINT_GOAL", "GO_POINT_SIMPLE", "GUIDED_TOUR", "INVESTIGATE", "PATROL", "SHOW_POINT", "TOUR");
    }

    @Test
    void indexListsEveryFileOfTheLibraryFolder() throws IOException {
        List<String> files;
        try (Stream<Path> list = Files.list(Path.of("library"))) {
            files = list.map(p -> p.getFileName().toString()).filter(n -> n.endsWith(".net.xml")).sorted().toList();
        }
        List<String> index = Files.readAllLines(Path.of("library/index.txt")).stream()
                .filter(l -> !l.isBlank() && !l.startsWith("#")).toList();

        assertThat(index).isEqualTo(files);
    }

    @Test
    void builtInNetAndItsRawXmlAreFoundByName() {
        NetLibrary library = NetLibrary.builtIn();

        assertThat(library.find("GO_POINT").map(PetriNet::name)).contains("GO_POINT");
        assertThat(library.xml("GO_POINT")).hasValueSatisfying(xml -> assertThat(xml).contains("name=\"GO_POINT\""));
        assertThat(library.find("NO_SUCH_NET")).isEmpty();
    }

    @Test
    void showPointRunsGoPointAsPn1AndSynchronisesAtStop() {
        PetriNet net = NetLibrary.builtIn().find("SHOW_POINT").orElseThrow();

        assertThat(net.places().stream().flatMap(p -> p.actions().stream()))
                .anySatisfy(a -> assertThat(a).isInstanceOfSatisfying(Action.RunNet.class, run -> {
                    assertThat(run.net()).isEqualTo("GO_POINT");
                    assertThat(run.id()).contains(Expr.of("'PN1'"));
                }));
        assertThat(net.arcs().stream().filter(a -> a.to().equals("stop")).map(a -> a.from()))
                .containsExactlyInAnyOrder("said", "faced");
        assertThat(net.transition("stop").map(Transition::name)).contains("STOP");
    }

    @Test
    void patrolLoopsOverItsPointsThroughGoPoint() {
        PetriNet net = NetLibrary.builtIn().find("PATROL").orElseThrow();

        Place go = net.place("go").orElseThrow();
        assertThat(go.actions()).singleElement().isInstanceOfSatisfying(Action.RunNet.class,
                run -> assertThat(run.net()).isEqualTo("GO_POINT"));
        assertThat(net.arcs()).anyMatch(a -> a.from().equals("go") && a.to().equals("arrived"))
                .anyMatch(a -> a.from().equals("arrived") && a.to().equals("go"));
    }

    @Test
    void folderNetsComeFirstThenTheBuiltInOnes() throws IOException {
        Files.writeString(dir.resolve("mine.net.xml"), net("GO_POINT", "mine"));
        Files.writeString(dir.resolve("extra.net.xml"), net("EXTRA", "p"));

        NetLibrary library = NetLibrary.of(List.of(dir));

        assertThat(library.find("GO_POINT").orElseThrow().places()).extracting(Place::id).containsExactly("mine");
        assertThat(library.names()).contains("EXTRA", "GO_POINT", "PATROL");
        assertThat(library.xml("EXTRA")).contains(net("EXTRA", "p"));
    }

    @Test
    void brokenFileIsReportedAndDoesNotHideTheOtherNets() throws IOException {
        Path broken = dir.resolve("broken.net.xml");
        Files.writeString(broken, "<net xmlns=\"urn:robograph:net:1\" name=\"B\">\n  <places>\n</net>\n");
        Files.writeString(dir.resolve("good.net.xml"), net("GOOD", "p"));

        NetLibrary library = NetLibrary.of(List.of(dir));

        assertThat(library.find("GOOD")).isPresent();
        assertThat(library.find("B")).isEmpty();
        assertThat(library.problems()).singleElement().satisfies(p -> {
            assertThat(p.source()).isEqualTo(broken.toString());
            assertThat(p.line()).isEqualTo(3);
        });
    }

    @Test
    void changedFileIsReadAgainOnTheNextFind() throws IOException {
        Path file = dir.resolve("n.net.xml");
        Files.writeString(file, net("N", "first"));
        NetLibrary library = NetLibrary.of(List.of(dir));
        assertThat(library.find("N").orElseThrow().places()).extracting(Place::id).containsExactly("first");

        Files.writeString(file, net("N", "second"));
        Files.setLastModifiedTime(file, FileTime.fromMillis(Files.getLastModifiedTime(file).toMillis() + 5000));

        assertThat(library.find("N").orElseThrow().places()).extracting(Place::id).containsExactly("second");
    }

    @Test
    void netDefinedTwiceInFoldersKeepsTheFirstAndSaysSo() throws IOException {
        Files.writeString(dir.resolve("a.net.xml"), net("TWICE", "a"));
        Path second = dir.resolve("b.net.xml");
        Files.writeString(second, net("TWICE", "b"));

        NetLibrary library = NetLibrary.of(List.of(dir));

        assertThat(library.find("TWICE").orElseThrow().places()).extracting(Place::id).containsExactly("a");
        assertThat(library.problems()).extracting(SourceProblem::source).containsExactly(second.toString());
    }
}
