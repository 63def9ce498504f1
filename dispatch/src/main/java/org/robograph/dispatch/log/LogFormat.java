package org.robograph.dispatch.log;

/** Names and escaping of the {@code *.log.xml} format (see dispatch/README.md). */
final class LogFormat {
    static final String NAMESPACE = "urn:robograph:log:1";
    static final String ROOT = "dispatcher-log";

    private LogFormat() {
    }

    /** Escapes for an attribute value or text on one line: newlines and tabs become character references. */
    static String escape(String s) {
        StringBuilder b = null;
        for (int i = 0; i < s.length(); i++) {
            char c = s.charAt(i);
            String rep = switch (c) {
                case '&' -> "&amp;";
                case '<' -> "&lt;";
                case '>' -> "&gt;";
                case '"' -> "&quot;";
                case '\n' -> "&#10;";
                case '\r' -> "&#13;";
                case '\t' -> "&#9;";
                default -> null;
            };
            if (rep == null && c < 0x20) {
                rep = "";
            }
            if (rep != null) {
                if (b == null) {
                    b = new StringBuilder(s.length() + 16).append(s, 0, i);
                }
                b.append(rep);
            } else if (b != null) {
                b.append(c);
            }
        }
        return b == null ? s : b.toString();
    }
}
