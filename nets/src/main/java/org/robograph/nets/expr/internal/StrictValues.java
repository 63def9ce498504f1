package org.robograph.nets.expr.internal;

import java.util.AbstractList;
import java.util.AbstractMap;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Read-only views of maps and lists in which reading a field that is absent fails (NET-FORMAT.md:
 * evaluation is strict) instead of yielding null. Nested values are wrapped on access.
 */
public final class StrictValues {
    private StrictValues() {
    }

    public static Object wrap(String what, Object value) {
        if (value instanceof StrictMap || value instanceof StrictList) {
            return value;
        }
        if (value instanceof Map<?, ?> map) {
            return new StrictMap(what, map);
        }
        if (value instanceof List<?> list) {
            return new StrictList(what, list);
        }
        return value;
    }

    /** Plain copies of wrapped values, so results never leak the views. */
    public static Object unwrap(Object value) {
        if (value instanceof StrictMap m) {
            value = m.delegate;
        } else if (value instanceof StrictList l) {
            value = l.delegate;
        }
        if (value instanceof Map<?, ?> map) {
            Map<String, Object> copy = new LinkedHashMap<>();
            map.forEach((k, v) -> copy.put(String.valueOf(k), unwrap(v)));
            return copy;
        }
        if (value instanceof List<?> list) {
            List<Object> copy = new ArrayList<>(list.size());
            list.forEach(v -> copy.add(unwrap(v)));
            return copy;
        }
        if (value != null && value.getClass().isArray() && !value.getClass().getComponentType().isPrimitive()) {
            List<Object> copy = new ArrayList<>();
            for (Object v : (Object[]) value) {
                copy.add(unwrap(v));
            }
            return copy;
        }
        if (value instanceof int[] ints) {
            List<Object> copy = new ArrayList<>();
            for (int v : ints) {
                copy.add(v);
            }
            return copy;
        }
        if (value instanceof double[] doubles) {
            List<Object> copy = new ArrayList<>();
            for (double v : doubles) {
                copy.add(v);
            }
            return copy;
        }
        return value;
    }

    /** Thrown on a read of an absent field; the message names the field and where it was read. */
    public static final class MissingFieldException extends RuntimeException {
        private static final long serialVersionUID = 1L;

        MissingFieldException(String message) {
            super(message);
        }
    }

    @ExposedToExpressions
    public static final class StrictMap extends AbstractMap<String, Object> {
        private final String what;
        private final Map<?, ?> delegate;

        StrictMap(String what, Map<?, ?> delegate) {
            this.what = what;
            this.delegate = delegate;
        }

        @Override
        public Object get(Object key) {
            if (!delegate.containsKey(key)) {
                throw new MissingFieldException(what + " has no field '" + key + "'");
            }
            return wrap(what + "." + key, delegate.get(key));
        }

        @Override
        public Object getOrDefault(Object key, Object fallback) {
            return delegate.containsKey(key) ? get(key) : fallback;
        }

        @Override
        public boolean containsKey(Object key) {
            return delegate.containsKey(key);
        }

        @Override
        public int size() {
            return delegate.size();
        }

        @Override
        @SuppressWarnings("unchecked")
        public Set<Entry<String, Object>> entrySet() {
            return ((Map<String, Object>) delegate).entrySet();
        }
    }

    @ExposedToExpressions
    public static final class StrictList extends AbstractList<Object> {
        private final String what;
        private final List<?> delegate;

        StrictList(String what, List<?> delegate) {
            this.what = what;
            this.delegate = delegate;
        }

        @Override
        public Object get(int index) {
            if (index < 0 || index >= delegate.size()) {
                throw new MissingFieldException(what + " has no element " + index + " (size " + delegate.size() + ")");
            }
            return wrap(what + "[" + index + "]", delegate.get(index));
        }

        @Override
        public int size() {
            return delegate.size();
        }
    }
}
