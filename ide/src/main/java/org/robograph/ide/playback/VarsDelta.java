package org.robograph.ide.playback;

import java.util.LinkedHashMap;
import java.util.Map;
import org.robograph.dispatch.runner.Json;

/**
 * A {@code vars} attribute split into its top-level fields, each value kept as JSON text: the index pass
 * merges deltas without building values; {@link Track#state()} reads them when an instance is shown.
 */
final class VarsDelta {
    private VarsDelta() {
    }

    /** Field name to JSON text of its value, in order; Jackson only when a name has escapes. */
    static Map<String, String> split(String json) {
        Map<String, String> out = new LinkedHashMap<>();
        mergeInto(json, out);
        return out;
    }

    /** Puts each top-level field of the object {@code json} into {@code out} (the index pass: no map per line). */
    static void mergeInto(String json, Map<String, String> out) {
        if (!splitInto(json, out)) {
            out.putAll(viaJackson(json));
        }
    }

    /** False when the text is not the simple form; {@code out} then has only whole fields put before. */
    private static boolean splitInto(String json, Map<String, String> out) {
        int n = json.length();
        int i = skip(json, 0);
        if (i >= n || json.charAt(i) != '{') {
            return false;
        }
        i = skip(json, i + 1);
        if (i < n && json.charAt(i) == '}') {
            return true;
        }
        while (i < n) {
            if (json.charAt(i) != '"') {
                return false;
            }
            int close = json.indexOf('"', i + 1);
            if (close < 0 || hasBackslash(json, i + 1, close)) {
                return false;
            }
            String name = json.substring(i + 1, close);
            i = skip(json, close + 1);
            if (i >= n || json.charAt(i) != ':') {
                return false;
            }
            int start = skip(json, i + 1);
            int end = valueEnd(json, start);
            if (end < 0) {
                return false;
            }
            out.put(name, json.substring(start, end).strip());
            i = skip(json, end);
            if (i < n && json.charAt(i) == ',') {
                i = skip(json, i + 1);
            } else if (i < n && json.charAt(i) == '}') {
                return true;
            } else {
                return false;
            }
        }
        return false;
    }

    /** Where the value starting at {@code i} ends (at the {@code ,} or {@code }} after it); -1 if never. */
    private static int valueEnd(String s, int i) {
        int depth = 0;
        boolean inString = false;
        for (int k = i; k < s.length(); k++) {
            char c = s.charAt(k);
            if (inString) {
                if (c == '\\') {
                    k++;
                } else if (c == '"') {
                    inString = false;
                }
            } else if (c == '"') {
                inString = true;
            } else if (c == '{' || c == '[') {
                depth++;
            } else if (c == '}' || c == ']') {
                if (depth == 0) {
                    return c == '}' ? k : -1;
                }
                depth--;
            } else if (c == ',' && depth == 0) {
                return k;
            }
        }
        return -1;
    }

    private static boolean hasBackslash(String s, int from, int to) {
        for (int k = from; k < to; k++) {
            if (s.charAt(k) == '\\') {
                return true;
            }
        }
        return false;
    }

    private static int skip(String s, int i) {
        while (i < s.length() && Character.isWhitespace(s.charAt(i))) {
            i++;
        }
        return i;
    }

    private static Map<String, String> viaJackson(String json) {
        Map<String, String> out = new LinkedHashMap<>();
        Json.readMap(json).forEach((k, v) -> out.put(k, Json.write(v)));
        return out;
    }

    /**
     * A value's JSON text read back (a plain string when it is not JSON): integers, plain strings and
     * literals by hand, as Jackson would type them, so showing a state rarely needs Jackson.
     */
    static Object value(String text) {
        if (text.matches("-?(0|[1-9][0-9]{0,8})")) {
            return Integer.valueOf(text);
        }
        switch (text) {
            case "true" -> {
                return Boolean.TRUE;
            }
            case "false" -> {
                return Boolean.FALSE;
            }
            case "null" -> {
                return null;
            }
            default -> {
            }
        }
        if (text.length() >= 2 && text.charAt(0) == '"' && text.indexOf('"', 1) == text.length() - 1
                && text.indexOf('\\') < 0) {
            return text.substring(1, text.length() - 1);
        }
        return Json.tryRead(text).map(x -> x == Json.NULL ? null : x).orElse(text);
    }
}
