package org.robograph.jipc.protocol;

import java.util.Arrays;

/**
 * A client-name pattern: a name whose last segment may be {@code *} (one or more trailing segments), e.g.
 * {@code r1/*}, {@code *}. As a compatible extension a {@code *} in another position matches exactly one
 * segment ({@code *}{@code /dispatch}), which the access-control examples need.
 */
public final class NamePattern {
    /** Matches every name. */
    public static final NamePattern ANY = new NamePattern("*", new String[] {"*"});

    private final String text;
    private final String[] segments;
    private final boolean exact;

    private NamePattern(String text, String[] segments) {
        this.text = text;
        this.segments = segments;
        this.exact = Arrays.stream(segments).noneMatch("*"::equals);
    }

    /** Parses a pattern; throws {@link IllegalArgumentException} naming the problem. */
    public static NamePattern parse(String text) {
        if ("*".equals(text)) {
            return ANY;
        }
        if (text == null || text.isEmpty() || text.length() > 256) {
            throw new IllegalArgumentException("empty or too long name pattern");
        }
        String[] segments = text.split("/", -1);
        for (String s : segments) {
            if (!"*".equals(s) && !Names.isValidName(s)) {
                throw new IllegalArgumentException("invalid name pattern '" + text + "'");
            }
        }
        return new NamePattern(text, segments);
    }

    /** True when this pattern names exactly one client (contains no {@code *}). */
    public boolean isExact() {
        return exact;
    }

    /** True when {@code name} (a concrete client name) matches. */
    public boolean matches(String name) {
        if (exact) {
            return text.equals(name);
        }
        int pos = 0;
        int len = name.length();
        for (int i = 0; i < segments.length; i++) {
            if (pos >= len) {
                return false;
            }
            String seg = segments[i];
            boolean last = i == segments.length - 1;
            boolean star = "*".equals(seg);
            if (star && last) {
                return true;
            }
            int end = name.indexOf('/', pos);
            if (end < 0) {
                end = len;
            }
            if (!star && (end - pos != seg.length() || !name.regionMatches(pos, seg, 0, seg.length()))) {
                return false;
            }
            if (last) {
                return end == len;
            }
            pos = end + 1;
        }
        return false;
    }

    /**
     * True when every name matched by {@code other} is also matched by this pattern
     * (used to check an addressed publish against an access rule).
     */
    public boolean covers(NamePattern other) {
        if (this == ANY) {
            return true;
        }
        String[] o = other.segments;
        for (int i = 0; i < segments.length; i++) {
            boolean last = i == segments.length - 1;
            if (i >= o.length) {
                return false;
            }
            boolean otherTail = i == o.length - 1 && "*".equals(o[i]);
            if ("*".equals(segments[i])) {
                if (last) {
                    return true;
                }
                if (otherTail) {
                    return false;
                }
            } else if (!segments[i].equals(o[i])) {
                return false;
            }
        }
        return o.length == segments.length;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof NamePattern p && p.text.equals(text);
    }

    @Override
    public int hashCode() {
        return text.hashCode();
    }

    @Override
    public String toString() {
        return text;
    }
}
