package org.robograph.ide.playback;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

/** The instances at one position of a {@link LogIndex}, moved forward one event at a time. */
public final class Replay {
    private final Map<String, Track> tracks;

    Replay(Map<String, Track> tracks) {
        this.tracks = tracks;
    }

    Track track(String dispatcher, String id) {
        return tracks.computeIfAbsent(Track.key(dispatcher, id), k -> new Track(dispatcher, id));
    }

    /** A copy that does not change when this one moves on (a checkpoint). */
    Replay copy() {
        Map<String, Track> c = new LinkedHashMap<>();
        tracks.forEach((k, t) -> c.put(k, t.copy()));
        return new Replay(c);
    }

    public Optional<InstanceState> instance(String dispatcher, String id) {
        return Optional.ofNullable(tracks.get(Track.key(dispatcher, id))).map(Track::state);
    }

    /** Every instance seen so far, in order of first appearance, by {@link InstanceState#key()}. */
    public Map<String, InstanceState> instances() {
        Map<String, InstanceState> m = new LinkedHashMap<>();
        tracks.forEach((k, t) -> m.put(k, t.state()));
        return m;
    }
}
