package org.robograph.systest;

import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;
import static org.assertj.core.api.Assertions.assertThat;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import com.tngtech.archunit.junit.AnalyzeClasses;
import com.tngtech.archunit.junit.ArchTest;
import com.tngtech.archunit.lang.ArchRule;
import org.junit.jupiter.api.Test;
import org.robograph.nets.archfixture.NetsClassImportingNetty;

/** The layering of ARCHITECTURE.md, written down once and checked on every build. */
@AnalyzeClasses(packages = "org.robograph", importOptions = ImportOption.DoNotIncludeTests.class)
class ArchitectureTest {

    @ArchTest
    static final ArchRule netsKnowsNothingOfNetworkingDispatchOrUi = noClasses()
            .that().resideInAPackage("org.robograph.nets..")
            .should().dependOnClassesThat().resideInAnyPackage(
                    "io.netty..", "javafx..", "java.awt..", "javax.swing..", "java.net.http..", "com.sun.jna..",
                    "org.robograph.jipc..", "org.robograph.dispatch..", "org.robograph.agent..",
                    "org.robograph.sim..", "org.robograph.ide..")
            .orShould().dependOnClassesThat().haveFullyQualifiedName("java.net.Socket")
            .orShould().dependOnClassesThat().haveFullyQualifiedName("java.net.ServerSocket")
            .because("nets is plain Java: the model, its XML, expressions and analysis");

    @ArchTest
    static final ArchRule netModelHasNoJacksonTypes = noClasses()
            .that().resideInAPackage("org.robograph.nets.model..")
            .should().dependOnClassesThat().resideInAnyPackage("com.fasterxml..", "org.apache.commons.jexl3..")
            .because("the XML mapping lives in adapter classes of nets.xml, JEXL behind nets.expr");

    @ArchTest
    static final ArchRule onlyTheIdeImportsJavaFx = noClasses()
            .that().resideOutsideOfPackages("org.robograph.ide..")
            .should().dependOnClassesThat().resideInAPackage("javafx..");

    @ArchTest
    static final ArchRule onlyTheRobotAgentImportsJna = noClasses()
            .that().resideOutsideOfPackages("org.robograph.agent..")
            .should().dependOnClassesThat().resideInAPackage("com.sun.jna..");

    @ArchTest
    static final ArchRule jipcClientNeverImportsTheBroker = noClasses()
            .that().resideInAnyPackage("org.robograph.jipc.client..", "org.robograph.jipc.protocol..")
            .should().dependOnClassesThat().resideInAPackage("org.robograph.jipc.broker..");

    @ArchTest
    static final ArchRule jipcKnowsNothingOfPetriNets = noClasses()
            .that().resideInAPackage("org.robograph.jipc..")
            .should().dependOnClassesThat().resideInAnyPackage(
                    "org.robograph.nets..", "org.robograph.dispatch..", "org.robograph.agent..",
                    "org.robograph.sim..", "org.robograph.ide..");

    @ArchTest
    static final ArchRule dispatcherReachesJipcOnlyThroughItsBusAdapter = noClasses()
            .that().resideInAPackage("org.robograph.dispatch..")
            .and().resideOutsideOfPackages("org.robograph.dispatch.bus..", "org.robograph.dispatch.cli..")
            .should().dependOnClassesThat().resideInAnyPackage("org.robograph.jipc..", "io.netty..")
            .because("dispatch talks to the world through one small Bus interface");

    @ArchTest
    static final ArchRule lowerLayersNeverImportHigherOnes = noClasses()
            .that().resideInAnyPackage("org.robograph.dispatch..")
            .should().dependOnClassesThat().resideInAnyPackage(
                    "org.robograph.agent..", "org.robograph.sim..", "org.robograph.ide..");

    @Test
    void aNettyImportIsCaughtByTheRuleItBreaks() {
        JavaClasses violating = new ClassFileImporter().importClasses(NetsClassImportingNetty.class);
        assertThat(netsKnowsNothingOfNetworkingDispatchOrUi.evaluate(violating).hasViolation()).isTrue();
    }
}
