package org.robograph.nets.validation;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;

class NetValidatorTest {
    @Test
    void validNetHasNoProblems() {
        PetriNet net = PetriNet.builder("OK")
                .parameter(Parameter.withDefault("timeout", ValueType.NUMBER, "120"))
                .variable(Variable.of("return", ValueType.STRING, "'none'"))
                .markedPlace("a", new Action.StartTimer("go", Expr.of("params.timeout")))
                .finalPlace("b")
                .transition("t", new Trigger.OnTimer("go"), "timer.elapsed('go') > 1",
                        new Action.SetVariable("return", Expr.of("'timeout'")))
                .chain("a", "t", "b")
                .build();

        assertThat(NetValidator.validate(net)).isEmpty();
    }

    @Test
    void duplicateIsReportedOnItsSecondOccurrence() {
        PetriNet net = PetriNet.builder("DUP").place("p").place("p").build();

        assertThat(NetValidator.validate(net))
                .containsExactly(new NetProblem(ElementRef.place("p"), "place 'p': duplicate id 'p'", 1));
    }

    @Test
    void guardProblemNamesTheTransitionAndTheColumn() {
        PetriNet net = PetriNet.builder("G").markedPlace("p")
                .transition("stop", Trigger.OnMessage.of("autonomous_stopped"), "msg.ok && vars.x")
                .arc("p", "stop").build();

        assertThat(NetValidator.validate(net)).containsExactly(new NetProblem(ElementRef.transition("stop"),
                "transition 'stop': guard: undeclared variable 'x' (column 11)"));
    }

    @Test
    void arcBetweenUnknownEndsNamesBoth() {
        PetriNet net = PetriNet.builder("A").place("p").arc("x", "y").build();

        assertThat(NetValidator.validate(net)).extracting(NetProblem::message).containsExactly(
                "arc 'x->y' refers to unknown place or transition 'x'",
                "arc 'x->y' refers to unknown place or transition 'y'");
    }

    @Test
    void netWithoutPlacesIsInvalid() {
        assertThat(NetValidator.validate(PetriNet.builder("EMPTY").build()))
                .containsExactly(new NetProblem(ElementRef.net("EMPTY"), "net 'EMPTY' has no place"));
    }

    @Test
    void reflectionOutsideStringLiteralsIsRefused() {
        PetriNet net = PetriNet.builder("R")
                .markedPlace("p", new Action.LogMessage(Expr.of("'.getClass()' + sender.getClass()")))
                .build();

        assertThat(NetValidator.validate(net)).extracting(NetProblem::message).containsExactly(
                "place 'p': log: access to Java classes is not allowed ('getClass') (column 24)");
    }

    @Test
    void unreachablePlaceAndSourceTransitionAreWarningsNotErrors() {
        PetriNet net = PetriNet.builder("W").markedPlace("p").place("q").transition("t").arc("t", "p").build();

        assertThat(NetValidator.validate(net)).isEmpty();
        assertThat(NetValidator.warnings(net)).extracting(NetProblem::message).containsExactly(
                "place 'q' can never be marked: it is not marked initially and no transition leads to it",
                "transition 't' has no input place: it is always enabled");
    }
}
