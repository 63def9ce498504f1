package org.robograph.nets.model;

import java.math.BigDecimal;
import java.math.BigInteger;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;

/** The types a parameter, a variable or a message field may declare. */
public enum ValueType {
    NUMBER, INTEGER, STRING, BOOLEAN, LIST, MAP, ANY;

    /** The name used in net files and schemas, e.g. {@code number}. */
    public String xmlName() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static Optional<ValueType> fromXmlName(String name) {
        return Arrays.stream(values()).filter(t -> t.xmlName().equals(name)).findFirst();
    }

    /** Whether a runtime value (as produced by JSON or an expression) has this type. */
    public boolean accepts(Object value) {
        if (value == null) {
            return this == ANY;
        }
        return switch (this) {
            case NUMBER -> value instanceof Number;
            case INTEGER -> isIntegral(value);
            case STRING -> value instanceof CharSequence;
            case BOOLEAN -> value instanceof Boolean;
            case LIST -> value instanceof List<?> || value.getClass().isArray();
            case MAP -> value instanceof Map<?, ?>;
            case ANY -> true;
        };
    }

    private static boolean isIntegral(Object value) {
        if (value instanceof Integer || value instanceof Long || value instanceof Short
                || value instanceof Byte || value instanceof BigInteger) {
            return true;
        }
        if (value instanceof Double d) {
            return !d.isInfinite() && d == Math.rint(d);
        }
        if (value instanceof Float f) {
            return !f.isInfinite() && f == Math.rint(f);
        }
        if (value instanceof BigDecimal b) {
            return b.stripTrailingZeros().scale() <= 0;
        }
        return false;
    }
}
