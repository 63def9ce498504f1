package org.robograph.jipc.protocol;

/** A message-type pattern: an exact type, a prefix ending in {@code *} ({@code Petri_*}), or {@code *}. */
public final class TypePattern {
    /** Matches every type. */
    public static final TypePattern ANY = new TypePattern("*", "");

    private final String text;
    private final String prefix;

    private TypePattern(String text, String prefix) {
        this.text = text;
        this.prefix = prefix;
    }

    /** Parses a type pattern; throws {@link IllegalArgumentException} naming the problem. */
    public static TypePattern parse(String text) {
        if ("*".equals(text)) {
            return ANY;
        }
        if (text != null && text.endsWith("*")) {
            String prefix = text.substring(0, text.length() - 1);
            if (Names.isValidType(prefix)) {
                return new TypePattern(text, prefix);
            }
        } else if (Names.isValidType(text)) {
            return new TypePattern(text, null);
        }
        throw new IllegalArgumentException("invalid type pattern '" + text + "'");
    }

    /** True when the pattern names one type only. */
    public boolean isExact() {
        return prefix == null;
    }

    public boolean matches(String type) {
        return prefix == null ? text.equals(type) : type.startsWith(prefix);
    }

    /** True when every type matched by {@code other} is matched by this. */
    public boolean covers(TypePattern other) {
        if (prefix == null) {
            return other.prefix == null && other.text.equals(text);
        }
        return other.prefix == null ? other.text.startsWith(prefix) : other.prefix.startsWith(prefix);
    }

    /** True when some type could match both. */
    public boolean overlaps(TypePattern other) {
        return covers(other) || other.covers(this)
                || (prefix == null && other.matches(text)) || (other.prefix == null && matches(other.text));
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof TypePattern p && p.text.equals(text);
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
