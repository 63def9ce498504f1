package org.robograph.dispatch.runner;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The runner's input: one JSON object per line, {@code {"at": seconds, "type": "...", "from": "name",
 * "to": "name", "data": {...}}}; {@code from} defaults to {@code local}, {@code to} and {@code data} are
 * optional. Lines are delivered in order of {@code at}, equal times in file order. Blank lines and lines starting with {@code #} or {@code //} are skipped.
 */
public final class EventsFile {
    /** One line of the file. */
    public record Line(int number, double at, String type, String from, Optional<String> to, Map<String, Object> data) {
    }

    private EventsFile() {
    }

    public static List<Line> read(Path file) throws IOException {
        List<Line> out = new ArrayList<>();
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        for (int n = 0; n < lines.size(); n++) {
            String text = lines.get(n).strip();
            if (text.isEmpty() || text.startsWith("#") || text.startsWith("//")) {
                continue;
            }
            String where = file + ":" + (n + 1) + ": ";
            Map<String, Object> m;
            try {
                m = Json.readMap(text);
            } catch (IllegalArgumentException e) {
                throw new InvalidInputException(where + "not a JSON object: " + e.getMessage());
            }
            for (String key : m.keySet()) {
                if (!List.of("at", "type", "from", "to", "data").contains(key)) {
                    throw new InvalidInputException(where + "unknown field '" + key + "'");
                }
            }
            Object at = m.getOrDefault("at", 0);
            if (!(at instanceof Number num) || num.doubleValue() < 0 || Double.isNaN(num.doubleValue())) {
                throw new InvalidInputException(where + "'at' must be a number of seconds >= 0");
            }
            if (!(m.get("type") instanceof String type) || type.isBlank()) {
                throw new InvalidInputException(where + "'type' must be a non-empty string");
            }
            Object from = m.getOrDefault("from", "local");
            if (!(from instanceof String)) {
                throw new InvalidInputException(where + "'from' must be a string");
            }
            Object to = m.get("to");
            if (to != null && !(to instanceof String)) {
                throw new InvalidInputException(where + "'to' must be a string");
            }
            Object data = m.getOrDefault("data", Map.of());
            if (!(data instanceof Map<?, ?>)) {
                throw new InvalidInputException(where + "'data' must be an object");
            }
            double seconds = num.doubleValue();
            @SuppressWarnings("unchecked")
            Map<String, Object> d = (Map<String, Object>) data;
            out.add(new Line(n + 1, seconds, type, (String) from, Optional.ofNullable((String) to), d));
        }
        out.sort(java.util.Comparator.comparingDouble(Line::at));
        return out;
    }
}
