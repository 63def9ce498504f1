package org.robograph.ide.monitor;

import java.util.ArrayList;
import java.util.List;

/**
 * A guard split at its top-level {@code &&} / {@code ||} (also JEXL's {@code and} / {@code or}), outside
 * strings and brackets, so that each part can be evaluated alone: "which part is false?". A guard wrapped
 * in one pair of parentheses is unwrapped first.
 */
public final class GuardParts {
    /** One part and the operator before it ({@code ""} for the first). */
    public record Part(String joiner, String source) {
    }

    private GuardParts() {
    }

    public static List<Part> split(String guard) {
        String s = unwrap(guard.strip());
        List<Part> out = new ArrayList<>();
        int depth = 0;
        char quote = 0;
        int start = 0;
        String joiner = "";
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            if (quote != 0) {
                if (c == '\\') {
                    i++;
                } else if (c == quote) {
                    quote = 0;
                }
                continue;
            }
            if (c == '\'' || c == '"') {
                quote = c;
            } else if (c == '(' || c == '[' || c == '{') {
                depth++;
            } else if (c == ')' || c == ']' || c == '}') {
                depth--;
            } else if (depth == 0) {
                String op = operatorAt(s, i);
                if (op != null) {
                    out.add(new Part(joiner, s.substring(start, i).strip()));
                    joiner = op.strip();
                    i += op.length() - 1;
                    start = i + 1;
                }
            }
        }
        out.add(new Part(joiner, s.substring(start).strip()));
        if (out.stream().anyMatch(p -> p.source().isEmpty())) {
            return List.of(new Part("", guard.strip()));
        }
        return out;
    }

    private static String operatorAt(String s, int i) {
        if (s.startsWith("&&", i) || s.startsWith("||", i)) {
            return s.substring(i, i + 2);
        }
        for (String word : new String[] {"and", "or"}) {
            if (s.startsWith(word, i) && (i == 0 || !identifier(s.charAt(i - 1)))
                    && (i + word.length() == s.length() || !identifier(s.charAt(i + word.length())))
                    && i > 0 && Character.isWhitespace(s.charAt(i - 1))) {
                return word;
            }
        }
        return null;
    }

    private static boolean identifier(char c) {
        return Character.isLetterOrDigit(c) || c == '_' || c == '.' || c == '$';
    }

    /** {@code (a && b)} becomes {@code a && b}; {@code (a) && (b)} stays. */
    private static String unwrap(String s) {
        while (s.length() > 1 && s.charAt(0) == '(' && closing(s, 0) == s.length() - 1) {
            s = s.substring(1, s.length() - 1).strip();
        }
        return s;
    }

    private static int closing(String s, int open) {
        int depth = 0;
        char quote = 0;
        for (int i = open; i < s.length(); i++) {
            char c = s.charAt(i);
            if (quote != 0) {
                if (c == '\\') {
                    i++;
                } else if (c == quote) {
                    quote = 0;
                }
            } else if (c == '\'' || c == '"') {
                quote = c;
            } else if (c == '(') {
                depth++;
            } else if (c == ')' && --depth == 0) {
                return i;
            }
        }
        return -1;
    }
}
