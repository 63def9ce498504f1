package org.robograph.dispatch.bus;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.robograph.jipc.protocol.TypePattern;

/**
 * Client-name and type patterns exactly as the broker matches them (JIPC.md; the parsing and matching
 * live in {@code org.robograph.jipc.protocol}), so the in-memory bus and trigger scopes agree with JIPC:
 * {@code r1/*} matches {@code r1/nav} and {@code r1/a/b}, not {@code r1}; {@code *}{@code /dispatch} matches
 * one segment; {@code *} matches every name. Parsed patterns are cached: they come from nets and configs.
 */
public final class NamePattern {
    private static final int CACHE_LIMIT = 4096;
    private static final Map<String, org.robograph.jipc.protocol.NamePattern> NAMES = new ConcurrentHashMap<>();
    private static final Map<String, TypePattern> TYPES = new ConcurrentHashMap<>();

    private NamePattern() {
    }

    /** Whether {@code name} matches {@code pattern}; a malformed pattern matches nothing. */
    public static boolean matches(String pattern, String name) {
        org.robograph.jipc.protocol.NamePattern parsed = NAMES.get(pattern);
        if (parsed == null) {
            try {
                parsed = org.robograph.jipc.protocol.NamePattern.parse(pattern);
            } catch (IllegalArgumentException e) {
                return false;
            }
            if (NAMES.size() < CACHE_LIMIT) {
                NAMES.put(pattern, parsed);
            }
        }
        return parsed.matches(name);
    }

    /** The namespace scope of a client: {@code r1/*} for {@code r1/dispatch}, {@code *} for a one-segment name. */
    public static String namespaceOf(String name) {
        int slash = name.indexOf('/');
        return slash < 0 ? "*" : name.substring(0, slash) + "/*";
    }

    /** Type patterns: a name, or a prefix ending in {@code *} ({@code Foo*}, {@code *}); malformed matches nothing. */
    public static boolean typeMatches(String pattern, String type) {
        TypePattern parsed = TYPES.get(pattern);
        if (parsed == null) {
            try {
                parsed = TypePattern.parse(pattern);
            } catch (IllegalArgumentException e) {
                return false;
            }
            if (TYPES.size() < CACHE_LIMIT) {
                TYPES.put(pattern, parsed);
            }
        }
        return parsed.matches(type);
    }
}
