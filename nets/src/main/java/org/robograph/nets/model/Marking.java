package org.robograph.nets.model;

import java.util.Arrays;
import java.util.stream.IntStream;

/**
 * The set of marked places of a binary net, as a bit set over place indexes (declaration order).
 * Immutable; {@link FiringRule} also works directly on the packed words for the analyzer's hot loop.
 */
public final class Marking {
    private final int placeCount;
    private final long[] words;

    // takes ownership of words: callers in this package pass a fresh array
    Marking(int placeCount, long[] words) {
        this.placeCount = placeCount;
        this.words = words;
    }

    public static int wordsFor(int placeCount) {
        return (placeCount + 63) >>> 6;
    }

    public static Marking empty(int placeCount) {
        if (placeCount < 0) {
            throw new IllegalArgumentException("negative place count " + placeCount);
        }
        return new Marking(placeCount, new long[wordsFor(placeCount)]);
    }

    public static Marking of(int placeCount, int... marked) {
        long[] w = new long[wordsFor(placeCount)];
        for (int p : marked) {
            checkIndex(p, placeCount);
            w[p >>> 6] |= 1L << p;
        }
        return new Marking(placeCount, w);
    }

    /** Wraps a copy of packed words; bits at or above {@code placeCount} must be clear. */
    public static Marking fromWords(int placeCount, long[] words) {
        if (words.length != wordsFor(placeCount)) {
            throw new IllegalArgumentException("expected " + wordsFor(placeCount) + " words, got " + words.length);
        }
        int tail = placeCount & 63;
        if (tail != 0 && (words[words.length - 1] >>> tail) != 0) {
            throw new IllegalArgumentException("bits set beyond place " + (placeCount - 1));
        }
        return new Marking(placeCount, words.clone());
    }

    public int placeCount() {
        return placeCount;
    }

    public boolean isMarked(int place) {
        checkIndex(place, placeCount);
        return (words[place >>> 6] & (1L << place)) != 0;
    }

    public Marking with(int place) {
        checkIndex(place, placeCount);
        long[] w = words.clone();
        w[place >>> 6] |= 1L << place;
        return new Marking(placeCount, w);
    }

    public Marking without(int place) {
        checkIndex(place, placeCount);
        long[] w = words.clone();
        w[place >>> 6] &= ~(1L << place);
        return new Marking(placeCount, w);
    }

    public boolean isEmpty() {
        for (long w : words) {
            if (w != 0) {
                return false;
            }
        }
        return true;
    }

    public int count() {
        int n = 0;
        for (long w : words) {
            n += Long.bitCount(w);
        }
        return n;
    }

    /** Marked place indexes, ascending. */
    public IntStream marked() {
        return IntStream.range(0, placeCount).filter(this::isMarked);
    }

    /** A copy of the packed words (bit {@code p} of word {@code p / 64} is place {@code p}). */
    public long[] toWords() {
        return words.clone();
    }

    long[] words() {
        return words;
    }

    private static void checkIndex(int place, int placeCount) {
        if (place < 0 || place >= placeCount) {
            throw new IndexOutOfBoundsException("place index " + place + " outside 0.." + (placeCount - 1));
        }
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Marking m && m.placeCount == placeCount && Arrays.equals(m.words, words);
    }

    @Override
    public int hashCode() {
        return 31 * placeCount + Arrays.hashCode(words);
    }

    @Override
    public String toString() {
        return Arrays.toString(marked().toArray());
    }
}
