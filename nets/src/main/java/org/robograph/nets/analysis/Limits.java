package org.robograph.nets.analysis;

/**
 * Bounds on an exploration. Reaching either stops it with an incomplete result; the memory bound is
 * also capped by what the JVM can still allocate, so exploration never ends in an OutOfMemoryError.
 *
 * @param maxStates  most reachable markings to store
 * @param maxMemory  most bytes for the state store, hash table, parents, edges and SCC arrays
 */
public record Limits(long maxStates, long maxMemory) {
    public static final Limits DEFAULT = new Limits(10_000_000, 2L << 30);

    public Limits {
        if (maxStates < 1) {
            throw new IllegalArgumentException("max-states must be positive, got " + maxStates);
        }
        if (maxMemory < 1 << 16) {
            throw new IllegalArgumentException("max-memory must be at least 64 KiB, got " + maxMemory);
        }
    }

    /** Parses sizes such as {@code 512M}, {@code 2G}, {@code 2GiB}, {@code 100000}. */
    public static long parseSize(String text) {
        String s = text.trim().toUpperCase(java.util.Locale.ROOT).replace("IB", "").replace("B", "");
        long unit = 1;
        if (!s.isEmpty()) {
            switch (s.charAt(s.length() - 1)) {
                case 'K' -> unit = 1L << 10;
                case 'M' -> unit = 1L << 20;
                case 'G' -> unit = 1L << 30;
                case 'T' -> unit = 1L << 40;
                default -> unit = 1;
            }
        }
        if (unit != 1) {
            s = s.substring(0, s.length() - 1);
        }
        try {
            return Math.multiplyExact(Long.parseLong(s.trim()), unit);
        } catch (NumberFormatException | ArithmeticException e) {
            throw new IllegalArgumentException("not a size: '" + text + "' (use e.g. 512M or 2G)", e);
        }
    }
}
