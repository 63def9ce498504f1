package org.robograph.nets.analysis;

import java.lang.invoke.MethodHandles;
import java.lang.invoke.VarHandle;

/**
 * The visited set: an open-addressing hash table (linear probing, power-of-two size) from markings to state
 * numbers, holding each marking's words <em>inline</em> so that a probe reads the table and nothing else.
 * Slot {@code i} is {@code slots[i * stride ..]}: a header {@code hash << 32 | state + 1} (0 when empty), then
 * the marking's words.
 * <p>
 * One thread writes (the explorer that numbers states); others may look up at the same time. A slot is
 * written words first and header last, with release semantics; a reader reads the header, and only when
 * its hash matches does it fence (acquire) and read the words, so a reader that sees a header sees its
 * marking: a concurrent lookup can miss a state being added (the writer looks again before adding), never
 * report a wrong one. (An acquiring read of every header probed instead of the fence after a hash match was
 * a fifth slower on philosophers_20. Headers are single aligned longs, which 64-bit JVMs read whole.)
 * Growing builds a new table; readers still holding the old one only miss the states added since.
 */
final class MarkingTable {
    private static final VarHandle SLOT = MethodHandles.arrayElementVarHandle(long[].class);

    private final long[] slots;
    private final int words;
    private final int stride;
    private final int mask;
    private final int last;

    MarkingTable(int capacity, int words) {
        if (Integer.bitCount(capacity) != 1) {
            throw new IllegalArgumentException("capacity must be a power of two: " + capacity);
        }
        this.words = words;
        this.stride = words + 1;
        this.slots = new long[capacity * stride];
        this.mask = capacity - 1;
        this.last = slots.length - 1;
    }

    /** Bytes a table of {@code capacity} slots takes. */
    static long bytes(long capacity, int words) {
        return capacity * (words + 1) * 8L;
    }

    int capacity() {
        return mask + 1;
    }

    long bytes() {
        return slots.length * 8L;
    }

    static int hash(long[] m, int off, int words) {
        long h = 0x9E3779B97F4A7C15L;
        for (int w = 0; w < words; w++) {
            h = (h ^ m[off + w]) * 0xBF58476D1CE4E5B9L;
            h ^= h >>> 31;
        }
        return (int) (h ^ (h >>> 32));
    }

    /**
     * Reads the home slot of hash {@code h} and the cache line after it (a slot may straddle two, and probing
     * goes on), so that a later {@link #find} hits the cache. Returns what it read, for the caller to keep,
     * so that the loads are not optimised away. Touching many slots in one loop overlaps their misses.
     */
    long touch(int h) {
        int at = (h & mask) * stride;
        return slots[at] + slots[Math.min(at + 8, last)];
    }

    /** The slot holding the marking {@code m[off .. off + words)}, or {@code -1 - s} for the empty slot s ending the search. */
    int find(long[] m, int off, int h) {
        final long[] t = slots;
        final int stride = this.stride;
        final int words = this.words;
        int slot = h & mask;
        while (true) {
            int base = slot * stride;
            long header = t[base];
            if (header == 0) {
                return -1 - slot;
            }
            if ((int) (header >>> 32) == h) {
                // the marking was written before this header (release): read it only after the header
                VarHandle.acquireFence();
                if (sameMarking(t, base + 1, m, off)) {
                    return slot;
                }
            }
            slot = (slot + 1) & mask;
        }
    }

    private boolean sameMarking(long[] t, int at, long[] m, int off) {
        for (int w = 0; w < words; w++) {
            if (t[at + w] != m[off + w]) {
                return false;
            }
        }
        return true;
    }

    /** The state number in an occupied slot. */
    int state(int slot) {
        return (int) slots[slot * stride] - 1;
    }

    /** The first empty slot from the home slot of {@code h}: where a marking not in the table goes. */
    int freeSlot(int h) {
        int slot = h & mask;
        while (slots[slot * stride] != 0) {
            slot = (slot + 1) & mask;
        }
        return slot;
    }

    /** Writes state {@code state} with marking {@code m[off ..]} and hash {@code h} into the empty {@code slot}. */
    void put(int slot, long[] m, int off, int h, int state) {
        int base = slot * stride;
        System.arraycopy(m, off, slots, base + 1, words);
        SLOT.setRelease(slots, base, ((long) h << 32) | (state + 1L));
    }

    /** A table of {@code capacity} slots holding every entry of this one. */
    MarkingTable grownTo(int capacity) {
        MarkingTable next = new MarkingTable(capacity, words);
        long[] to = next.slots;
        for (int from = 0; from < slots.length; from += stride) {
            long header = slots[from];
            if (header != 0) {
                int slot = (int) (header >>> 32) & next.mask;
                while (to[slot * stride] != 0) {
                    slot = (slot + 1) & next.mask;
                }
                System.arraycopy(slots, from, to, slot * stride, stride);
            }
        }
        return next;
    }
}
