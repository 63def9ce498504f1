package org.robograph.ide.monitor;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.Dispatcher;
import org.robograph.dispatch.runner.Json;

/**
 * The payloads of the operator's requests as the dispatcher defines them (NET-FORMAT.md "Dispatcher
 * messages"): {@code Run_Petri_Net} and {@code Cancel_Petri_Net}, and the arguments typed for a start.
 */
public final class TaskRequests {
    public static final String RUN = Dispatcher.RUN;
    public static final String CANCEL = Dispatcher.CANCEL;
    public static final String ACCEPTED = Dispatcher.ACCEPTED;
    public static final String REJECTED = Dispatcher.REJECTED;

    private TaskRequests() {
    }

    /** {@code net}, {@code id}, {@code priority}, {@code mode} ({@code serial}/{@code parallel}), {@code args}. */
    public static Map<String, Object> run(String net, String id, Map<String, Object> args, int priority, String mode) {
        Map<String, Object> d = new LinkedHashMap<>();
        d.put("net", net);
        d.put("id", id);
        d.put("priority", priority);
        d.put("mode", mode);
        d.put("args", args);
        return d;
    }

    /** {@code id}, {@code reason} and, when given, the {@code priority} that outranks a task of another owner. */
    public static Map<String, Object> cancel(String id, Optional<Integer> priority, String reason) {
        Map<String, Object> d = new LinkedHashMap<>();
        d.put("id", id);
        priority.ifPresent(p -> d.put("priority", p));
        d.put("reason", reason);
        return d;
    }

    /**
     * Arguments as typed: a JSON object, or {@code name=value} pairs separated by commas or new lines, each
     * value JSON ({@code 1.5}, {@code true}, {@code "text"}, {@code [1,2]}) or else a plain string.
     */
    public static Map<String, Object> parseArgs(String text) {
        String s = text.strip();
        if (s.isEmpty()) {
            return Map.of();
        }
        if (s.startsWith("{")) {
            return Json.readMap(s);
        }
        Map<String, Object> out = new LinkedHashMap<>();
        for (String pair : topLevel(s)) {
            if (pair.isBlank()) {
                continue;
            }
            int eq = pair.indexOf('=');
            if (eq <= 0) {
                throw new IllegalArgumentException("'" + pair.strip() + "' is not name=value");
            }
            String value = pair.substring(eq + 1).strip();
            out.put(pair.substring(0, eq).strip(), Json.tryRead(value).map(v -> v == Json.NULL ? null : v).orElse(value));
        }
        return out;
    }

    /** Splits at commas and new lines outside brackets and quotes. */
    private static java.util.List<String> topLevel(String s) {
        java.util.List<String> parts = new java.util.ArrayList<>();
        int depth = 0;
        boolean quoted = false;
        int start = 0;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (quoted) {
                if (c == '\\') {
                    i++;
                } else if (c == '"') {
                    quoted = false;
                }
            } else if (c == '"') {
                quoted = true;
            } else if (c == '[' || c == '{') {
                depth++;
            } else if (c == ']' || c == '}') {
                depth--;
            } else if ((c == ',' || c == '\n') && depth == 0) {
                parts.add(s.substring(start, i));
                start = i + 1;
            }
        }
        parts.add(s.substring(start));
        return parts;
    }
}
