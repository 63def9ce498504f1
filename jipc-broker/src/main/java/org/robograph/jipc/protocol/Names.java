package org.robograph.jipc.protocol;

/** Validation of client names and message type names. */
public final class Names {
    private Names() {
    }

    /** True for {@code segment(/segment)*} with segments of {@code [A-Za-z0-9_.-]}. */
    public static boolean isValidName(String name) {
        if (name == null || name.isEmpty() || name.length() > 256) {
            return false;
        }
        boolean segmentEmpty = true;
        for (int i = 0; i < name.length(); i++) {
            char c = name.charAt(i);
            if (c == '/') {
                if (segmentEmpty) {
                    return false;
                }
                segmentEmpty = true;
            } else if (isSegmentChar(c)) {
                segmentEmpty = false;
            } else {
                return false;
            }
        }
        return !segmentEmpty;
    }

    /** True for a message type name: 1..256 characters of {@code [A-Za-z0-9_.:/$-]}. */
    public static boolean isValidType(String type) {
        if (type == null || type.isEmpty() || type.length() > 256) {
            return false;
        }
        for (int i = 0; i < type.length(); i++) {
            char c = type.charAt(i);
            if (!(isSegmentChar(c) || c == '/' || c == ':' || c == '$')) {
                return false;
            }
        }
        return true;
    }

    static boolean isSegmentChar(char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')
                || c == '_' || c == '.' || c == '-';
    }
}
