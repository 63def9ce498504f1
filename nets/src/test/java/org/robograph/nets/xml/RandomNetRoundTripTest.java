package org.robograph.nets.xml;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

import org.robograph.nets.model.Action;
import org.robograph.nets.model.Arc;
import org.robograph.nets.model.ArcKind;
import org.robograph.nets.model.Expr;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.model.Place;
import org.robograph.nets.model.Position;
import org.robograph.nets.model.RunMode;
import org.robograph.nets.model.Transition;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.ValueType;
import org.robograph.nets.model.Variable;
import org.robograph.nets.validation.NetValidator;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/** Random valid nets, with every element, action and trigger kind, survive the trip through XML exactly. */
class RandomNetRoundTripTest {
    /** Valid expressions over the declared names below, with characters XML must escape. */
    private static final List<String> EXPRESSIONS = List.of("1", "params.x + 2.5", "vars.count * 2 % 3",
            "msg.ok && vars.count < 3", "'a < b & \"c\"'", "[1, 2, 3]", "{'x': params.x, 'y': -1}",
            "now > 10 ? 'late' : 'early'", "last('pose') == null", "timer.running('t') || !true",
            "distance(0, 0, params.x, 1) >= 1", "sender + '/x'");

    @Property(tries = 200)
    void randomValidNetRoundTripsThroughXml(@ForAll("nets") PetriNet net) {
        assertThat(NetValidator.validate(net)).as("generator makes valid nets").isEmpty();

        String xml = NetWriter.write(net);
        PetriNet read = NetReader.read(xml, "random.net.xml");

        assertThat(read).isEqualTo(net);
        assertThat(NetWriter.write(read)).isEqualTo(xml);
    }

    private static Arbitrary<Expr> expr() {
        return Arbitraries.of(EXPRESSIONS).map(Expr::of);
    }

    /** Labels and descriptions: printable text with markup characters, tabs and line breaks. */
    private static Arbitrary<String> text() {
        return Arbitraries.strings().withCharRange(' ', '~').withChars('é', '→', '\t', '\n', '\r', 'ß')
                .ofMaxLength(20);
    }

    private static Arbitrary<Optional<Position>> position() {
        return position1().optional();
    }

    private static Arbitrary<Position> position1() {
        Arbitrary<Double> coordinate = Arbitraries.oneOf(
                Arbitraries.integers().between(-2000, 2000).map(Integer::doubleValue),
                Arbitraries.doubles().between(-1e6, 1e6));
        return Combinators.combine(coordinate, coordinate).as(Position::new);
    }

    private static Arbitrary<List<NamedExpr>> named() {
        return Combinators.combine(Arbitraries.strings().alpha().ofMinLength(1).ofMaxLength(6), expr())
                .as(NamedExpr::new).list().ofMaxSize(3).uniqueElements(NamedExpr::name);
    }

    private static Arbitrary<Action> action() {
        Arbitrary<Action> publishFields = Combinators.combine(Arbitraries.of("set_goal", "say_text", "stop"),
                expr().optional(), named()).as((type, to, fields) -> new Action.Publish(type, to, fields, Optional.empty()));
        Arbitrary<Action> publishData = Combinators.combine(Arbitraries.of("say_text"), expr())
                .as((type, data) -> new Action.Publish(type, Optional.empty(), List.of(), Optional.of(data)));
        Arbitrary<Action> set = Combinators.combine(Arbitraries.of("count", "return"), expr()).as(Action.SetVariable::new);
        Arbitrary<Action> start = expr().map(e -> new Action.StartTimer("t", e));
        Arbitrary<Action> stop = Arbitraries.of("t", "u").map(Action.StopTimer::new);
        Arbitrary<Action> run = Combinators.combine(Arbitraries.of("GO_POINT", "PATROL"), expr().optional(),
                expr().optional(), Arbitraries.of(RunMode.class).optional(), expr().optional(), named())
                .as(Action.RunNet::new);
        Arbitrary<Action> cancel = expr().map(Action.CancelNet::new);
        Arbitrary<Action> log = expr().map(Action.LogMessage::new);
        return Arbitraries.oneOf(publishFields, publishData, set, start, stop, run, cancel, log);
    }

    private static Arbitrary<Optional<Trigger>> trigger() {
        Arbitrary<Trigger> message = Combinators.combine(Arbitraries.of("navigator_plan", "End_Petri_Net"),
                Arbitraries.of("r1/*", "*/navigator").optional()).as(Trigger.OnMessage::new);
        Arbitrary<Trigger> timer = Arbitraries.just(new Trigger.OnTimer("t"));
        return Arbitraries.oneOf(message, timer).optional();
    }

    @Provide
    Arbitrary<PetriNet> nets() {
        Arbitrary<List<Place>> places = Combinators.combine(text(), Arbitraries.of(true, false),
                Arbitraries.of(true, false), position(), action().list().ofMaxSize(3))
                .as((name, marked, fin, pos, actions) -> new Place("?", name, marked, fin, pos, actions))
                .list().ofMinSize(1).ofMaxSize(5);
        Arbitrary<List<Transition>> transitions = Combinators.combine(text(), position(),
                Arbitraries.integers().between(-5, 5), trigger(), expr().optional(), action().list().ofMaxSize(3))
                .as((name, pos, prio, trig, guard, actions) -> new Transition("?", name, pos, prio, trig, guard, actions))
                .list().ofMaxSize(4);
        Arbitrary<List<Integer>> arcSeeds = Arbitraries.integers().between(0, 1_000_000).list().ofMaxSize(12);
        Arbitrary<Optional<String>> description = text().map(String::strip).optional();
        return Combinators.combine(places, transitions, arcSeeds, description, position1().list().ofMaxSize(3))
                .as(RandomNetRoundTripTest::assemble);
    }

    private static PetriNet assemble(List<Place> rawPlaces, List<Transition> rawTransitions, List<Integer> arcSeeds,
                                     Optional<String> description, List<Position> bends) {
        List<Place> places = new ArrayList<>();
        for (int i = 0; i < rawPlaces.size(); i++) {
            Place p = rawPlaces.get(i);
            List<Action> actions = new ArrayList<>(p.actions());
            if (i == 0) {
                actions.add(new Action.StartTimer("t", Expr.of("5")));
            }
            places.add(new Place("p" + i, p.name(), p.marked(), p.isFinal(), p.position(), actions));
        }
        List<Transition> transitions = new ArrayList<>();
        for (int i = 0; i < rawTransitions.size(); i++) {
            Transition t = rawTransitions.get(i);
            transitions.add(new Transition("t" + i, t.name(), t.position(), t.priority(), t.trigger(), t.guard(),
                    t.actions()));
        }
        Map<String, Arc> arcs = new LinkedHashMap<>();
        if (!transitions.isEmpty()) {
            for (int seed : arcSeeds) {
                String place = "p" + seed % places.size();
                String transition = "t" + (seed / 7) % transitions.size();
                ArcKind kind = ArcKind.values()[(seed / 13) % 3];
                boolean intoTransition = kind != ArcKind.NORMAL || (seed / 3) % 2 == 0;
                Optional<String> id = (seed / 5) % 2 == 0 ? Optional.of("a" + arcs.size()) : Optional.empty();
                List<Position> points = (seed / 11) % 2 == 0 ? bends : List.of();
                Arc arc = intoTransition ? new Arc(id, place, transition, kind, points)
                        : new Arc(id, transition, place, kind, points);
                arcs.putIfAbsent(arc.from() + " " + arc.to(), arc);
            }
        }
        return new PetriNet("RANDOM", description,
                List.of(Parameter.required("x", ValueType.NUMBER), Parameter.withDefault("n", ValueType.INTEGER, "3"),
                        Parameter.withDefault("who", ValueType.STRING, "'r1'")),
                List.of(Variable.of("count", ValueType.INTEGER, "0"), Variable.of("return", ValueType.ANY, "params.x")),
                places, transitions, new ArrayList<>(arcs.values()));
    }
}
