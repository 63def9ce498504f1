package org.robograph.ide.editor.analysis;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.function.BiConsumer;
import java.util.stream.Collectors;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.ReadOnlyBooleanProperty;
import javafx.beans.property.ReadOnlyIntegerProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import org.robograph.nets.model.FiringRule;
import org.robograph.nets.model.Marking;
import org.robograph.nets.model.PetriNet;

/**
 * Plays a firing sequence: the markings after 0..n firings, computed once with the dispatcher's
 * {@link FiringRule} from the analysed net's initial marking, and a position among them. Each position
 * is handed to a sink (the canvas overlay) as the marked place ids and the transition just fired.
 * Playing advances one step per {@link #tick()}; the view drives ticks from a timer, tests call it.
 */
public final class FiringPlayerViewModel {
    private final BiConsumer<Set<String>, Optional<String>> show;
    private final Runnable hide;
    private final IntegerProperty position = new SimpleIntegerProperty();
    private final IntegerProperty steps = new SimpleIntegerProperty();
    private final BooleanProperty loaded = new SimpleBooleanProperty();
    private final BooleanProperty playing = new SimpleBooleanProperty();
    private final StringProperty positionText = new SimpleStringProperty("No sequence");
    private List<String> sequence = List.of();
    private List<Set<String>> markings = List.of();

    /**
     * @param show receives the marked places and the transition fired last (none at position 0)
     * @param hide called when nothing is loaded any more
     */
    public FiringPlayerViewModel(BiConsumer<Set<String>, Optional<String>> show, Runnable hide) {
        this.show = show;
        this.hide = hide;
    }

    /**
     * Loads {@code sequence} (transition ids) over {@code net} and shows position 0, the initial marking.
     *
     * @throws IllegalArgumentException when a transition is unknown or not enabled where the sequence fires it
     */
    public void load(PetriNet net, List<String> sequence) {
        FiringRule rule = FiringRule.of(net);
        List<Set<String>> out = new ArrayList<>();
        Marking m = rule.initialMarking();
        out.add(marked(rule, m));
        for (String id : sequence) {
            int t = rule.transitionIndex(id).orElseThrow(() ->
                    new IllegalArgumentException("no transition '" + id + "' in net '" + net.name() + "'"));
            try {
                m = rule.fire(m, t);
            } catch (IllegalStateException e) {
                throw new IllegalArgumentException(e.getMessage(), e);
            }
            out.add(marked(rule, m));
        }
        this.sequence = List.copyOf(sequence);
        this.markings = List.copyOf(out);
        playing.set(false);
        steps.set(sequence.size());
        loaded.set(true);
        moveTo(0);
    }

    /** Unloads the sequence; the sink is told to show the document's own marks again. */
    public void clear() {
        sequence = List.of();
        markings = List.of();
        playing.set(false);
        loaded.set(false);
        steps.set(0);
        position.set(0);
        positionText.set("No sequence");
        hide.run();
    }

    private static Set<String> marked(FiringRule rule, Marking m) {
        return m.marked().mapToObj(rule::placeId).collect(Collectors.toUnmodifiableSet());
    }

    public void first() {
        pause();
        moveTo(0);
    }

    public void back() {
        pause();
        moveTo(position.get() - 1);
    }

    public void forward() {
        pause();
        moveTo(position.get() + 1);
    }

    public void last() {
        pause();
        moveTo(steps.get());
    }

    /** Starts playing (from the start when at the end). */
    public void play() {
        if (!loaded.get()) {
            return;
        }
        if (position.get() >= steps.get()) {
            moveTo(0);
        }
        playing.set(position.get() < steps.get());
    }

    public void pause() {
        playing.set(false);
    }

    /** One step of playing; stops at the end. */
    public void tick() {
        if (!playing.get()) {
            return;
        }
        moveTo(position.get() + 1);
        if (position.get() >= steps.get()) {
            playing.set(false);
        }
    }

    private void moveTo(int p) {
        if (!loaded.get()) {
            return;
        }
        int k = Math.max(0, Math.min(steps.get(), p));
        position.set(k);
        Optional<String> fired = k == 0 ? Optional.empty() : Optional.of(sequence.get(k - 1));
        positionText.set(k == 0 ? "Initial marking (0 / " + steps.get() + ")"
                : "Step " + k + " / " + steps.get() + ": fired " + fired.get());
        show.accept(markings.get(k), fired);
    }

    /** Marked place ids at position {@code k} (0 = initial marking). */
    public Set<String> markingAt(int k) {
        return markings.get(k);
    }

    public Set<String> currentMarking() {
        return loaded.get() ? markings.get(position.get()) : Set.of();
    }

    public List<String> sequence() {
        return sequence;
    }

    public ReadOnlyIntegerProperty positionProperty() {
        return position;
    }

    public ReadOnlyIntegerProperty stepsProperty() {
        return steps;
    }

    public ReadOnlyBooleanProperty loadedProperty() {
        return loaded;
    }

    public ReadOnlyBooleanProperty playingProperty() {
        return playing;
    }

    public StringProperty positionTextProperty() {
        return positionText;
    }
}
