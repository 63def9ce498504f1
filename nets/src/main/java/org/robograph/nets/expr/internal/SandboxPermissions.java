package org.robograph.nets.expr.internal;

import java.lang.reflect.Constructor;
import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.util.Map;
import java.util.Set;
import org.apache.commons.jexl3.introspection.JexlPermissions;

/**
 * Deny by default: expressions may call only side-effect-free methods of value types and the
 * project's own function objects. No constructors, no fields, no {@code getClass}, no reflection.
 */
public final class SandboxPermissions implements JexlPermissions {
    private static final Set<String> STRING_METHODS = Set.of("length", "isEmpty", "isBlank", "substring", "indexOf",
            "lastIndexOf", "startsWith", "endsWith", "contains", "toUpperCase", "toLowerCase", "trim", "strip",
            "charAt", "equals", "equalsIgnoreCase", "compareTo", "replace", "split", "concat", "matches");
    private static final Set<String> COLLECTION_METHODS = Set.of("size", "isEmpty", "contains", "containsKey",
            "containsValue", "get", "indexOf", "equals", "getOrDefault");
    private static final Set<String> NUMBER_METHODS = Set.of("intValue", "longValue", "doubleValue", "equals",
            "compareTo");
    private static final Map<Class<?>, Set<String>> ALLOWED = Map.ofEntries(
            Map.entry(String.class, STRING_METHODS),
            Map.entry(CharSequence.class, Set.of("length", "charAt")),
            Map.entry(Comparable.class, Set.of("compareTo")),
            Map.entry(Object.class, Set.of("equals", "toString")),
            Map.entry(Number.class, NUMBER_METHODS),
            Map.entry(Integer.class, NUMBER_METHODS),
            Map.entry(Long.class, NUMBER_METHODS),
            Map.entry(Double.class, NUMBER_METHODS),
            Map.entry(java.util.Map.class, COLLECTION_METHODS),
            Map.entry(java.util.List.class, COLLECTION_METHODS),
            Map.entry(java.util.Collection.class, COLLECTION_METHODS),
            Map.entry(java.util.AbstractMap.class, COLLECTION_METHODS),
            Map.entry(java.util.AbstractList.class, COLLECTION_METHODS),
            Map.entry(java.util.AbstractCollection.class, COLLECTION_METHODS));

    @Override
    public boolean allow(Package pack) {
        return true;
    }

    @Override
    public boolean allow(Class<?> clazz) {
        if (clazz == null || clazz == Class.class || ClassLoader.class.isAssignableFrom(clazz)
                || clazz.getName().startsWith("java.lang.reflect") || clazz.getName().startsWith("java.lang.invoke")) {
            return false;
        }
        return true;
    }

    @Override
    public boolean allow(Constructor<?> ctor) {
        return false;
    }

    @Override
    public boolean allow(Field field) {
        return false;
    }

    @Override
    public boolean allow(Method method) {
        if (method == null || method.getName().equals("getClass")) {
            return false;
        }
        Class<?> owner = method.getDeclaringClass();
        if (owner.getPackageName().equals(SandboxPermissions.class.getPackageName())) {
            return owner.isAnnotationPresent(ExposedToExpressions.class);
        }
        Set<String> names = ALLOWED.get(owner);
        return names != null && names.contains(method.getName());
    }

    @Override
    public JexlPermissions compose(String... src) {
        return this;
    }
}
