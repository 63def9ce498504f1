package org.robograph.dispatch.log;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Optional;

/**
 * Parses the writer's own one-line form by hand ({@code <el a="v" .../>} or {@code <el ...>text</el>},
 * single spaces, the five entities and character references): StAX per line is too slow for a million
 * lines. Anything else answers null and is left to StAX, which also names what is wrong.
 */
final class LineParser {
    private LineParser() {
    }

    static LogReader.Entry parse(int lineNo, String s) {
        int n = s.length();
        if (n < 3 || s.charAt(0) != '<' || s.charAt(n - 1) != '>') {
            return null;
        }
        int i = 1;
        while (i < n && !isEnd(s.charAt(i))) {
            i++;
        }
        String element = s.substring(1, i);
        if (element.isEmpty() || element.startsWith("?") || element.startsWith("!")) {
            return null;
        }
        Map<String, String> attrs = new LinkedHashMap<>();
        while (true) {
            if (i >= n) {
                return null;
            }
            char c = s.charAt(i);
            if (c == '/') {
                return i == n - 2 ? new LogReader.Entry(lineNo, element, attrs, Optional.empty()) : null;
            }
            if (c == '>') {
                String close = "</" + element + ">";
                if (!s.endsWith(close) || n - close.length() < i + 1) {
                    return null;
                }
                String text = unescape(s.substring(i + 1, n - close.length()));
                if (text == null) {
                    return null;
                }
                return new LogReader.Entry(lineNo, element, attrs, text.isEmpty() ? Optional.empty() : Optional.of(text));
            }
            if (c != ' ') {
                return null;
            }
            i++;
            int eq = s.indexOf("=\"", i);
            if (eq <= i) {
                return null;
            }
            int end = s.indexOf('"', eq + 2);
            if (end < 0) {
                return null;
            }
            String name = s.substring(i, eq);
            String value = unescape(s.substring(eq + 2, end));
            if (value == null || !plainName(name) || attrs.put(name, value) != null) {
                return null;
            }
            i = end + 1;
        }
    }

    private static boolean plainName(String name) {
        for (int k = 0; k < name.length(); k++) {
            char c = name.charAt(k);
            if (!(Character.isLetterOrDigit(c) || c == '_' || c == '-' || c == '.')) {
                return false;
            }
        }
        return !name.isEmpty();
    }

    private static boolean isEnd(char c) {
        return c == ' ' || c == '/' || c == '>';
    }

    /** Resolves the five entities and character references; null when the text is not well-formed. */
    static String unescape(String s) {
        int amp = s.indexOf('&');
        if (s.indexOf('<') >= 0) {
            return null;
        }
        if (amp < 0) {
            return s;
        }
        StringBuilder b = new StringBuilder(s.length()).append(s, 0, amp);
        int i = amp;
        while (i < s.length()) {
            if (s.charAt(i) != '&') {
                int next = s.indexOf('&', i);
                int to = next < 0 ? s.length() : next;
                b.append(s, i, to);
                i = to;
                continue;
            }
            int semi = s.indexOf(';', i);
            if (semi < 0) {
                return null;
            }
            int len = semi - i - 1;
            if (len == 4 && s.startsWith("quot", i + 1)) {
                b.append('"');
            } else if (len == 3 && s.startsWith("amp", i + 1)) {
                b.append('&');
            } else if (len == 2 && s.startsWith("lt", i + 1)) {
                b.append('<');
            } else if (len == 2 && s.startsWith("gt", i + 1)) {
                b.append('>');
            } else if (len == 4 && s.startsWith("apos", i + 1)) {
                b.append('\'');
            } else if (len > 1 && s.charAt(i + 1) == '#') {
                try {
                    boolean hex = s.charAt(i + 2) == 'x';
                    b.appendCodePoint(Integer.parseInt(s, i + (hex ? 3 : 2), semi, hex ? 16 : 10));
                } catch (IllegalArgumentException e) {
                    return null;
                }
            } else {
                return null;
            }
            i = semi + 1;
        }
        return b.toString();
    }
}
