package org.robograph.ide.playback;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

/**
 * One log line parsed by hand (the writer's own one-line format: {@code <el a="v" .../>} or
 * {@code <el ...>text</el>}): StAX per line is too slow for indexing a million events.
 */
record LogLine(String element, Map<String, String> attributes, Optional<String> text) {

    /** Parses a line; empty when it is not one complete element. */
    static Optional<LogLine> parse(String s) {
        int n = s.length();
        if (n < 3 || s.charAt(0) != '<' || s.charAt(n - 1) != '>') {
            return Optional.empty();
        }
        int i = 1;
        while (i < n && !isEnd(s.charAt(i))) {
            i++;
        }
        String element = s.substring(1, i);
        Map<String, String> attrs = new LinkedHashMap<>();
        while (true) {
            while (i < n && s.charAt(i) == ' ') {
                i++;
            }
            if (i >= n) {
                return Optional.empty();
            }
            char c = s.charAt(i);
            if (c == '/') {
                return i == n - 2 ? Optional.of(new LogLine(element, attrs, Optional.empty())) : Optional.empty();
            }
            if (c == '>') {
                String close = "</" + element + ">";
                if (!s.endsWith(close) || n - close.length() < i + 1) {
                    return Optional.empty();
                }
                return Optional.of(new LogLine(element, attrs, Optional.of(unescape(s.substring(i + 1, n - close.length())))));
            }
            int eq = s.indexOf("=\"", i);
            if (eq < 0) {
                return Optional.empty();
            }
            int end = s.indexOf('"', eq + 2);
            if (end < 0) {
                return Optional.empty();
            }
            attrs.put(s.substring(i, eq), unescape(s.substring(eq + 2, end)));
            i = end + 1;
        }
    }

    /** The value of one attribute without parsing the whole line (indexing needs only {@code time}). */
    static Optional<String> quickAttr(String s, String name) {
        int at = s.indexOf(" " + name + "=\"");
        if (at < 0) {
            return Optional.empty();
        }
        int from = at + name.length() + 3;
        int end = s.indexOf('"', from);
        return end < 0 ? Optional.empty() : Optional.of(unescape(s.substring(from, end)));
    }

    static String elementOf(String s) {
        int i = 1;
        while (i < s.length() && !isEnd(s.charAt(i))) {
            i++;
        }
        return s.length() > 1 && s.charAt(0) == '<' ? s.substring(1, i) : "";
    }

    Optional<String> attr(String name) {
        return Optional.ofNullable(attributes.get(name));
    }

    private static boolean isEnd(char c) {
        return c == ' ' || c == '/' || c == '>';
    }

    static String unescape(String s) {
        int amp = s.indexOf('&');
        if (amp < 0) {
            return s;
        }
        StringBuilder b = new StringBuilder(s.length()).append(s, 0, amp);
        int i = amp;
        while (i < s.length()) {
            char c = s.charAt(i);
            int semi = c == '&' ? s.indexOf(';', i) : -1;
            if (semi < 0) {
                b.append(c);
                i++;
                continue;
            }
            String ent = s.substring(i + 1, semi);
            switch (ent) {
                case "amp" -> b.append('&');
                case "lt" -> b.append('<');
                case "gt" -> b.append('>');
                case "quot" -> b.append('"');
                case "apos" -> b.append('\'');
                default -> {
                    if (ent.startsWith("#x")) {
                        b.appendCodePoint(Integer.parseInt(ent.substring(2), 16));
                    } else if (ent.startsWith("#")) {
                        b.appendCodePoint(Integer.parseInt(ent.substring(1)));
                    } else {
                        b.append('&').append(ent).append(';');
                    }
                }
            }
            i = semi + 1;
        }
        return b.toString();
    }
}
