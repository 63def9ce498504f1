package org.robograph.dispatch;

import static com.tngtech.archunit.base.DescribedPredicate.not;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.resideInAPackage;
import static com.tngtech.archunit.core.domain.JavaClass.Predicates.type;
import static com.tngtech.archunit.lang.syntax.ArchRuleDefinition.noClasses;

import com.tngtech.archunit.core.domain.JavaClasses;
import com.tngtech.archunit.core.importer.ClassFileImporter;
import com.tngtech.archunit.core.importer.ImportOption;
import org.junit.jupiter.api.Test;

/** The layering of dispatch/README.md: the world only through the Bus, JIPC client side only. */
class ArchitectureTest {
    private static final JavaClasses MAIN = new ClassFileImporter()
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_TESTS)
            .withImportOption(ImportOption.Predefined.DO_NOT_INCLUDE_JARS)
            .importPackages("org.robograph.dispatch");

    @Test
    void neverImportsTheBrokerServer() {
        noClasses().should().dependOnClassesThat().resideInAPackage("org.robograph.jipc.broker..").check(MAIN);
    }

    @Test
    void onlyTheJipcBusAndTheCommandLineKnowJipc() {
        // bus.NamePattern reuses the protocol's pure pattern matching so scopes match exactly as the broker does
        noClasses().that().resideOutsideOfPackage("org.robograph.dispatch.cli..")
                .and().doNotHaveFullyQualifiedName("org.robograph.dispatch.bus.JipcBus")
                .should().dependOnClassesThat(resideInAPackage("org.robograph.jipc..")
                        .and(not(type(org.robograph.jipc.protocol.NamePattern.class)))
                        .and(not(type(org.robograph.jipc.protocol.TypePattern.class))))
                .check(MAIN);
    }

    @Test
    void theInterpreterKnowsNothingOfQueuesLogsJournalsOrTheCommandLine() {
        noClasses().that().resideInAPackage("org.robograph.dispatch.engine..")
                .should().dependOnClassesThat().resideInAnyPackage("org.robograph.dispatch.queue..",
                        "org.robograph.dispatch.log..", "org.robograph.dispatch.journal..", "org.robograph.dispatch.cli..",
                        "org.robograph.dispatch.runner..")
                .check(MAIN);
    }

    @Test
    void theQueueIsPureBookkeeping() {
        noClasses().that().resideInAPackage("org.robograph.dispatch.queue..")
                .should().dependOnClassesThat().resideInAnyPackage("org.robograph.dispatch", "org.robograph.dispatch.engine..",
                        "org.robograph.dispatch.bus..", "org.robograph.dispatch.log..", "org.robograph.dispatch.journal..",
                        "org.robograph.dispatch.cli..", "org.robograph.dispatch.runner..", "org.robograph.nets..")
                .check(MAIN);
    }
}
