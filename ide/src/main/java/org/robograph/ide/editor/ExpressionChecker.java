package org.robograph.ide.editor;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.robograph.nets.expr.DeclaredNames;
import org.robograph.nets.expr.ExpressionEngine;
import org.robograph.nets.expr.ExpressionProblem;

/**
 * Checks one expression as the user types: the engine's syntax and name checks, plus fields of
 * {@code msg} that the triggering message type does not declare in the catalog.
 */
public final class ExpressionChecker {
    private static final Pattern MSG_FIELD = Pattern.compile("\\bmsg\\s*\\.\\s*([A-Za-z_][A-Za-z0-9_]*)");
    private static final Pattern STRING = Pattern.compile("'(?:[^'\\\\]|\\\\.)*'|\"(?:[^\"\\\\]|\\\\.)*\"");

    private ExpressionChecker() {
    }

    /** Problems of {@code source}, each as "column N: message"; empty when fine. */
    public static List<String> check(String source, DeclaredNames declared, Optional<MessageType> message) {
        List<String> out = new ArrayList<>();
        if (source.isBlank()) {
            out.add("expression is empty");
            return out;
        }
        for (ExpressionProblem p : ExpressionEngine.shared().check(source, declared)) {
            out.add("column " + p.column() + ": " + p.message());
        }
        if (message.isPresent() && message.get().hasSchema()) {
            String code = blankStrings(source);
            Matcher m = MSG_FIELD.matcher(code);
            while (m.find()) {
                if (!message.get().fields().containsKey(m.group(1))) {
                    out.add("column " + (m.start(1) + 1) + ": message '" + message.get().type()
                            + "' has no field '" + m.group(1) + "' (fields: "
                            + String.join(", ", message.get().fields().keySet()) + ")");
                }
            }
        }
        return out;
    }

    /** The text with string literals blanked, so that {@code 'msg.x'} is not read as a field. */
    static String blankStrings(String source) {
        Matcher m = STRING.matcher(source);
        StringBuilder b = new StringBuilder(source);
        while (m.find()) {
            for (int i = m.start(); i < m.end(); i++) {
                b.setCharAt(i, ' ');
            }
        }
        return b.toString();
    }
}
