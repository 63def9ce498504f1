package org.robograph.ide.monitor;

import static org.assertj.core.api.Assertions.assertThat;

import java.time.Instant;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/** "Why isn't it firing?" from a net, an instance's values and the messages seen; no broker, no toolkit. */
class WhyNotFiringTest {
    private static final PetriNet NET = NetReader.read("""
            <net xmlns="urn:robograph:net:1" name="DOCK">
              <parameters><param name="min" type="number" default="20"/></parameters>
              <variables><var name="tries" type="number" initial="0"/></variables>
              <places>
                <place id="idle" marked="true"/>
                <place id="wait"/>
                <place id="docked"/>
                <place id="late" final="true"/>
              </places>
              <transitions>
                <transition id="begin"><start-timer name="patience" seconds="30"/></transition>
                <transition id="dock">
                  <on type="battery"/>
                  <guard>msg.level &lt; params.min &amp;&amp; vars.tries &lt; 3 &amp;&amp; last('door').open</guard>
                </transition>
                <transition id="give_up">
                  <on timer="patience"/>
                </transition>
              </transitions>
              <arcs>
                <arc from="idle" to="begin"/><arc from="begin" to="wait"/>
                <arc from="wait" to="dock"/><arc from="dock" to="docked"/>
                <arc from="wait" to="give_up"/><arc from="give_up" to="late"/>
              </arcs>
            </net>""", "dock");

    private static final long T0 = 1_000_000L;

    private static MonitoredInstance instance(Map<String, Object> vars, Map<String, Double> timers) {
        return new MonitoredInstance("r1/dispatch", "d1", "DOCK", "h", "running", List.of("wait"), vars, Optional.empty(),
                "op", 0, 5, Map.of("min", 20), timers, 100.0, 100.0, T0);
    }

    private static SeenMessages seen(int level, boolean open) {
        SeenMessages s = new SeenMessages();
        s.note(new SeenMessage("battery", "r1/battery", Instant.ofEpochMilli(T0), Map.of("level", level)));
        s.note(new SeenMessage("door", "r1/door", Instant.ofEpochMilli(T0), Map.of("open", open)));
        return s;
    }

    @Test
    void namesTheFalsePartOfTheGuardWithTheCurrentValues() {
        WhyNotFiring why = new WhyNotFiring(NET, instance(Map.of("tries", 3), Map.of()), seen(10, true), T0);
        assertThat(why.guard("dock")).extracting(WhyNotFiring.GuardCheck::source, WhyNotFiring.GuardCheck::outcome)
                .containsExactly(org.assertj.core.groups.Tuple.tuple("msg.level < params.min", "true"),
                        org.assertj.core.groups.Tuple.tuple("vars.tries < 3", "false"),
                        org.assertj.core.groups.Tuple.tuple("last('door').open", "true"));
        assertThat(why.explain("dock")).contains("Enabled by the marking")
                .contains("Guard: msg.level < params.min && vars.tries < 3 && last('door').open (false now)")
                .contains("&& vars.tries < 3  ->  false   <-- false");
    }

    @Test
    void theMessageTheTriggerWaitsForIsTheGuardsMsg() {
        WhyNotFiring why = new WhyNotFiring(NET, instance(Map.of("tries", 0), Map.of()), seen(80, false), T0);
        assertThat(why.guard("dock")).extracting(WhyNotFiring.GuardCheck::outcome).containsExactly("false", "true", "false");
    }

    @Test
    void aPartThatCannotBeEvaluatedSaysWhy() {
        WhyNotFiring why = new WhyNotFiring(NET, instance(Map.of("tries", 0), Map.of()), new SeenMessages(), T0);
        assertThat(why.guard("dock").get(0).outcome()).startsWith("cannot evaluate");
        assertThat(why.explain("dock")).contains("Waits for a message battery; not seen since the monitor connected");
    }

    @Test
    void theInspectorListsTheLastMessageOfEachAwaitedType() {
        WhyNotFiring why = new WhyNotFiring(NET, instance(Map.of("tries", 0), Map.of()), seen(10, true), T0);
        assertThat(why.awaited("dock")).extracting(SeenMessage::type, SeenMessage::from)
                .containsExactly(org.assertj.core.groups.Tuple.tuple("battery", "r1/battery"),
                        org.assertj.core.groups.Tuple.tuple("door", "r1/door"));
        assertThat(why.explain("dock")).contains("Last battery: from r1/battery at").contains("fields {level=10}");
    }

    @Test
    void aTimersRemainingTimeCountsDownFromTheSnapshot() {
        WhyNotFiring why = new WhyNotFiring(NET, instance(Map.of(), Map.of("patience", 30.0)), new SeenMessages(), T0 + 12_500);
        assertThat(why.explain("give_up")).contains("Waits for timer 'patience' to expire: 17.5 s left");
        WhyNotFiring stopped = new WhyNotFiring(NET, instance(Map.of(), Map.of()), new SeenMessages(), T0);
        assertThat(stopped.explain("give_up")).contains("not running at the last snapshot");
    }
}
