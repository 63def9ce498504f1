package org.robograph.ide.playback;

import java.util.Map;
import java.util.Optional;

/**
 * One event of the merged timeline with its full details: number (0-based), the file and line it comes
 * from, its time (dispatcher seconds; lines without a {@code time} carry the time of the status before
 * them in their file), the element and every attribute.
 */
public record LogEvent(int number, String file, String dispatcher, double time, String element,
                       Map<String, String> attributes, Optional<String> text) {

    /** One line for the event list: {@code #12 3.5s r1/dispatch fired main path}. */
    public String summary() {
        StringBuilder b = new StringBuilder().append('#').append(number + 1).append("  ")
                .append(LogIndex.formatTime(time)).append("  ").append(dispatcher).append("  ");
        if (element.equals("status")) {
            b.append(attributes.getOrDefault("kind", "?")).append(' ').append(attributes.getOrDefault("id", ""));
            Optional.ofNullable(attributes.get("transition")).ifPresent(t -> b.append(' ').append(t));
        } else {
            b.append(element);
            for (String k : new String[] {"type", "id", "from", "to"}) {
                Optional.ofNullable(attributes.get(k)).ifPresent(v -> b.append(' ').append(k).append('=').append(v));
            }
        }
        return b.toString();
    }

    /** Every attribute on its own line, then the text: the detail pane. */
    public String details() {
        StringBuilder b = new StringBuilder(summary()).append("\n\nfile: ").append(file).append('\n')
                .append("element: ").append(element).append('\n');
        attributes.forEach((k, v) -> b.append(k).append(": ").append(v).append('\n'));
        text.ifPresent(t -> b.append('\n').append(t));
        return b.toString();
    }
}
