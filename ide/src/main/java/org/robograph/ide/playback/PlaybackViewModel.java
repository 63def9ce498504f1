package org.robograph.ide.playback;

import java.io.IOException;
import java.nio.file.Path;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import javafx.beans.property.BooleanProperty;
import javafx.beans.property.DoubleProperty;
import javafx.beans.property.IntegerProperty;
import javafx.beans.property.SimpleBooleanProperty;
import javafx.beans.property.SimpleDoubleProperty;
import javafx.beans.property.SimpleIntegerProperty;
import javafx.beans.property.SimpleStringProperty;
import javafx.beans.property.StringProperty;
import javafx.collections.FXCollections;
import javafx.collections.ObservableList;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetReader;

/**
 * The play-logger without a toolkit: opens logs into a {@link LogIndex}, holds a position (how many
 * events have happened: 0..size), the instances' state there, and plays. Playing is driven from
 * outside through {@link #tick(double)} (the view's animation timer; tests tick by hand): each tick
 * moves the play clock by the real seconds elapsed times {@link #speedProperty()}.
 */
public final class PlaybackViewModel {
    private final IntegerProperty position = new SimpleIntegerProperty(0);
    private final IntegerProperty size = new SimpleIntegerProperty(0);
    private final DoubleProperty time = new SimpleDoubleProperty(0);
    private final DoubleProperty speed = new SimpleDoubleProperty(1);
    private final BooleanProperty playing = new SimpleBooleanProperty(false);
    private final StringProperty status = new SimpleStringProperty("No log open.");
    private final ObservableList<InstanceState> instances = FXCollections.observableArrayList();
    private final Map<String, PetriNet> nets = new HashMap<>();
    private Replay state;
    private LogIndex index;
    private double playClock;

    /** Opens one or several logs (merged on one timeline); replaces what was open. */
    public void open(List<Path> files) throws IOException {
        pause();
        LogIndex next = LogIndex.open(files);
        if (index != null) {
            index.close();
        }
        index = next;
        nets.clear();
        size.set(index.size());
        StringBuilder s = new StringBuilder().append(index.size()).append(" events from ").append(files.size())
                .append(files.size() == 1 ? " log" : " logs");
        if (!index.truncated().isEmpty()) {
            s.append("; ").append(String.join("; ", index.truncated()));
        }
        if (!index.problems().isEmpty()) {
            s.append("; ").append(index.problems().size()).append(" unreadable lines skipped (first: ")
                    .append(index.problems().get(0)).append(')');
        }
        status.set(s.toString());
        state = index.replayAt(0);
        moveTo(0);
    }

    public Optional<LogIndex> index() {
        return Optional.ofNullable(index);
    }

    public IntegerProperty positionProperty() {
        return position;
    }

    public IntegerProperty sizeProperty() {
        return size;
    }

    public DoubleProperty timeProperty() {
        return time;
    }

    public DoubleProperty speedProperty() {
        return speed;
    }

    public BooleanProperty playingProperty() {
        return playing;
    }

    public StringProperty statusProperty() {
        return status;
    }

    /** The instances at the current position, in order of first appearance: one tab each. */
    public ObservableList<InstanceState> instances() {
        return instances;
    }

    public Optional<InstanceState> instance(String dispatcher, String id) {
        return state == null ? Optional.empty() : state.instance(dispatcher, id);
    }

    /** The event that happened last (at position - 1), if any. */
    public Optional<LogEvent> currentEvent() {
        return index == null || position.get() == 0 ? Optional.empty() : Optional.of(index.event(position.get() - 1));
    }

    public int eventCount() {
        return index == null ? 0 : index.size();
    }

    public LogEvent event(int number) {
        return index.event(number);
    }

    /** The net an instance runs, read from the XML stored in the log (cached). */
    public Optional<PetriNet> net(String hash) {
        if (index == null) {
            return Optional.empty();
        }
        PetriNet cached = nets.get(hash);
        if (cached != null) {
            return Optional.of(cached);
        }
        Optional<PetriNet> net = index.netXml(hash).map(xml -> NetReader.read(xml, "log net " + hash));
        net.ifPresent(n -> nets.put(hash, n));
        return net;
    }

    /**
     * The timeline's markers over {@code buckets} columns (the slider's width in pixels): starts, ends,
     * refusals and log lines, one per column at most. Column {@code b} holds positions
     * {@code [b * size / buckets, (b + 1) * size / buckets)}.
     */
    public java.util.List<TimelineMarker> markers(int buckets) {
        if (index == null || index.size() == 0 || buckets <= 0) {
            return java.util.List.of();
        }
        java.util.List<TimelineMarker> out = new java.util.ArrayList<>();
        long n = index.size();
        for (int e : index.markedEvents()) {
            int b = (int) (e * (long) buckets / n);
            EventKind k = index.kind(e);
            TimelineMarker last = out.isEmpty() ? null : out.get(out.size() - 1);
            if (last != null && last.bucket() == b) {
                if (TimelineMarker.rank(k) > TimelineMarker.rank(last.kind())) {
                    out.set(out.size() - 1, new TimelineMarker(b, k, e));
                }
            } else {
                out.add(new TimelineMarker(b, k, e));
            }
        }
        return out;
    }

    /** Jumps to just after the next marked event (start, end, refusal, log line); false if there is none. */
    public boolean nextMarker() {
        if (index == null) {
            return false;
        }
        return index.nextMarked(position.get()).map(e -> {
            seek(e + 1);
            return true;
        }).orElse(false);
    }

    /** Jumps to just after the marked event before the current one; false if there is none. */
    public boolean previousMarker() {
        if (index == null) {
            return false;
        }
        return index.previousMarked(position.get() - 1).map(e -> {
            seek(e + 1);
            return true;
        }).orElse(false);
    }

    public boolean stepForward() {
        if (index == null || position.get() >= index.size()) {
            return false;
        }
        index.step(state, position.get());
        moveTo(position.get() + 1);
        return true;
    }

    public boolean stepBackward() {
        if (index == null || position.get() == 0) {
            return false;
        }
        seek(position.get() - 1);
        return true;
    }

    /** Jumps to a position: 0 (before the first event) to size (after the last). */
    public void seek(int to) {
        if (index == null) {
            return;
        }
        int p = Math.max(0, Math.min(index.size(), to));
        state = index.replayAt(p);
        moveTo(p);
    }

    /** Jumps to after event number {@code n} (1-based, as the list shows it). */
    public void seekEvent(int n) {
        seek(n);
    }

    /** Jumps to the last event at or before {@code t} seconds. */
    public void seekTime(double t) {
        if (index != null) {
            seek(index.positionAt(t));
            playClock = t;
        }
    }

    public void play() {
        if (index == null || position.get() >= index.size()) {
            return;
        }
        playClock = time.get();
        playing.set(true);
    }

    public void pause() {
        playing.set(false);
    }

    /** Advances playing by {@code realSeconds} of wall time; events up to the play clock happen. */
    public void tick(double realSeconds) {
        if (!playing.get() || index == null) {
            return;
        }
        playClock += realSeconds * speed.get();
        int target = index.positionAt(playClock);
        if (target - position.get() > LogIndex.CHECKPOINT_EVERY) {
            seek(target);
        } else {
            int p = position.get();
            while (p < target) {
                index.step(state, p++);
            }
            moveTo(p);
        }
        if (position.get() >= index.size()) {
            pause();
        }
    }

    /** Time first, so that listeners of the position see the time of that position. */
    private void moveTo(int p) {
        time.set(p == 0 ? 0 : index.time(p - 1));
        position.set(p);
        instances.setAll(state.instances().values());
    }

    public void close() {
        if (index != null) {
            index.close();
            index = null;
        }
    }
}
