package org.robograph.nets.analysis;

/**
 * The transition of every edge, in pages as narrow as the net allows: one byte per edge for up to 256
 * transitions, two for up to 65,536, four beyond. Edges outnumber states several times, so this is most of
 * what the graph weighs after the edge targets (on philosophers_20, 3 bytes fewer per edge save 180 MiB of
 * 1.1 GiB).
 */
final class EdgeTransitions {
    private final int width;
    private final int pageBits;
    private final int pageMask;
    private byte[][] bytes;
    private char[][] chars;
    private int[][] ints;
    private int pages;

    EdgeTransitions(int transitionCount, int pageBits) {
        this.width = transitionCount <= 1 << 8 ? 1 : transitionCount <= 1 << 16 ? 2 : 4;
        this.pageBits = pageBits;
        this.pageMask = (1 << pageBits) - 1;
        switch (width) {
            case 1 -> bytes = new byte[16][];
            case 2 -> chars = new char[16][];
            default -> ints = new int[16][];
        }
    }

    /** Bytes one page takes. */
    long pageBytes() {
        return (long) width << pageBits;
    }

    void addPage() {
        int size = 1 << pageBits;
        switch (width) {
            case 1 -> {
                bytes = pages == bytes.length ? java.util.Arrays.copyOf(bytes, pages * 2) : bytes;
                bytes[pages] = new byte[size];
            }
            case 2 -> {
                chars = pages == chars.length ? java.util.Arrays.copyOf(chars, pages * 2) : chars;
                chars[pages] = new char[size];
            }
            default -> {
                ints = pages == ints.length ? java.util.Arrays.copyOf(ints, pages * 2) : ints;
                ints[pages] = new int[size];
            }
        }
        pages++;
    }

    void set(long edge, int transition) {
        int page = (int) (edge >>> pageBits);
        int at = (int) edge & pageMask;
        switch (width) {
            case 1 -> bytes[page][at] = (byte) transition;
            case 2 -> chars[page][at] = (char) transition;
            default -> ints[page][at] = transition;
        }
    }

    int get(int edge) {
        int page = edge >>> pageBits;
        int at = edge & pageMask;
        return switch (width) {
            case 1 -> bytes[page][at] & 0xFF;
            case 2 -> chars[page][at];
            default -> ints[page][at];
        };
    }
}
