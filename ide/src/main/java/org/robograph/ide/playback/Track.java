package org.robograph.ide.playback;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.log.LogLines;

/**
 * One instance followed through the log, cheaply: a status line's fields taken by bytes, the marking and
 * the variables kept as JSON text; {@link #state()} builds the {@link InstanceState} when it is shown.
 */
final class Track {
    private final String dispatcher;
    private final String id;
    private String net = "?";
    private String hash = "";
    private String state = "?";
    private String marking = "[]"; // as written: escaped JSON
    private final Map<String, String> vars;
    private String lastFired; // as written: escaped
    private InstanceState shown;

    Track(String dispatcher, String id) {
        this(dispatcher, id, new LinkedHashMap<>());
    }

    private Track(String dispatcher, String id, Map<String, String> vars) {
        this.dispatcher = dispatcher;
        this.id = id;
        this.vars = vars;
    }

    String id() {
        return id;
    }

    static String key(String dispatcher, String id) {
        return dispatcher + " " + id;
    }

    /**
     * Applies a status line; {@code hash} is its net's hash, or null when the log does not hold the net;
     * {@code pool} shares the strings of repeated values (markings, transition names) between lines.
     */
    void apply(LogLines status, String netHash, Map<Integer, String> pool) {
        boolean fired = status.attributeIs("kind", "fired");
        String kind = fired ? "fired" : status.attribute("kind").orElse("?");
        state = switch (kind) {
            case "started", "resumed", "fired" -> "running";
            case "ended" -> "ended:" + status.attribute("status").orElse("?");
            default -> kind;
        };
        if (!status.attributeIs("net", net)) {
            net = status.attribute("net").orElse("?");
        }
        if (netHash != null) {
            hash = netHash;
        }
        marking = status.rawAttribute("marking", pool).orElse("[]");
        status.attribute("vars").ifPresent(v -> VarsDelta.mergeInto(v, vars));
        if (fired) {
            lastFired = status.rawAttribute("transition", pool).orElse(null);
        } else if (kind.equals("started")) {
            lastFired = null;
        }
        shown = null;
    }

    Track copy() {
        Track t = new Track(dispatcher, id, new LinkedHashMap<>(vars));
        t.net = net;
        t.hash = hash;
        t.state = state;
        t.marking = marking;
        t.lastFired = lastFired;
        t.shown = shown;
        return t;
    }

    InstanceState state() {
        if (shown == null) {
            Map<String, Object> values = new LinkedHashMap<>();
            vars.forEach((k, v) -> values.put(k, VarsDelta.value(v)));
            shown = new InstanceState(dispatcher, id, net, hash, state, LogIndex.marking(LogLines.unescape(marking)),
                    values, Optional.ofNullable(lastFired).map(LogLines::unescape));
        }
        return shown;
    }
}
