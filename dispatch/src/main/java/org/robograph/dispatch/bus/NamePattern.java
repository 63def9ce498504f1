package org.robograph.dispatch.bus;

/**
 * Client-name patterns of JIPC.md: a name whose last segment may be {@code *}, matching one or more
 * trailing segments ({@code r1/*} matches {@code r1/nav} and {@code r1/a/b}, not {@code r1}); {@code *}
 * matches every name.
 */
public final class NamePattern {
    private NamePattern() {
    }

    public static boolean matches(String pattern, String name) {
        if (pattern.equals("*")) {
            return true;
        }
        if (pattern.endsWith("/*")) {
            String prefix = pattern.substring(0, pattern.length() - 1);
            return name.length() > prefix.length() && name.startsWith(prefix);
        }
        return pattern.equals(name);
    }

    /** The namespace scope of a client: {@code r1/*} for {@code r1/dispatch}, {@code *} for a one-segment name. */
    public static String namespaceOf(String name) {
        int slash = name.indexOf('/');
        return slash < 0 ? "*" : name.substring(0, slash) + "/*";
    }

    /** Type patterns: a name, or a prefix ending in {@code *} ({@code Foo*}, {@code *}). */
    public static boolean typeMatches(String pattern, String type) {
        if (pattern.endsWith("*")) {
            return type.startsWith(pattern.substring(0, pattern.length() - 1));
        }
        return pattern.equals(type);
    }
}
