package org.robograph.ide.monitor;

import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.ConcurrentHashMap;
import org.robograph.dispatch.bus.NamePattern;

/**
 * The last message of each (type, sender) seen since connecting; written from the client's thread, read
 * from the UI thread. Bounded by the number of (type, sender) pairs on the bus.
 */
public final class SeenMessages {
    private final Map<String, SeenMessage> byTypeAndSender = new ConcurrentHashMap<>();

    public void note(SeenMessage m) {
        byTypeAndSender.put(m.type() + '\u0000' + m.from(), m);
    }

    /** The newest message of {@code type} from a sender matching {@code fromPattern} (null: anyone). */
    public Optional<SeenMessage> latest(String type, String fromPattern) {
        return byTypeAndSender.values().stream()
                .filter(m -> m.type().equals(type) && (fromPattern == null || NamePattern.matches(fromPattern, m.from())))
                .max(Comparator.comparing(SeenMessage::time));
    }

    /** Every sender's last message of {@code type}, newest first. */
    public List<SeenMessage> ofType(String type) {
        return byTypeAndSender.values().stream().filter(m -> m.type().equals(type))
                .sorted(Comparator.comparing(SeenMessage::time).reversed()).toList();
    }

    public void clear() {
        byTypeAndSender.clear();
    }
}
