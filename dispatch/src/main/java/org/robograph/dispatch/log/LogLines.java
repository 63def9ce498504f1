package org.robograph.dispatch.log;

import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.Map;
import java.util.Optional;

/**
 * Scans a {@code *.log.xml} line by line as bytes, without decoding: each line's byte offset in the
 * file, its length, its number and whether it ended with a newline (a last line without one may be cut
 * short by a crash). Attributes of the current line are found by bytes ({@link #attribute}), so an index
 * over millions of lines decodes only what it needs; {@link #text()} decodes the whole line.
 */
public final class LogLines implements Closeable {
    private final InputStream in;
    private final byte[] buf;
    private int pos;
    private int lim;
    private long bufStart;
    private byte[] line = new byte[0];
    private int length;
    private long offset;
    private int number;
    private boolean newline;
    private int attrCount = -1;
    private int[] attrAt = new int[16];

    public LogLines(InputStream in) {
        this(in, new byte[1 << 16]);
    }

    private LogLines(InputStream in, byte[] buf) {
        this.in = in;
        this.buf = buf;
    }

    /** One line already read (re-read by offset from an index) to look at its attributes. */
    public static LogLines of(byte[] bytes) {
        LogLines l = new LogLines(InputStream.nullInputStream(), new byte[0]);
        l.line = bytes;
        l.length = bytes.length;
        l.number = 1;
        return l;
    }

    /** Moves to the next line; false at the end of the file. */
    public boolean next() throws IOException {
        offset = bufStart + pos;
        length = 0;
        newline = false;
        attrCount = -1;
        while (true) {
            if (pos == lim) {
                bufStart += lim;
                pos = 0;
                lim = Math.max(0, in.read(buf));
                if (lim == 0) {
                    if (length > 0) {
                        number++;
                        return true;
                    }
                    return false;
                }
            }
            int start = pos;
            while (pos < lim && buf[pos] != '\n') {
                pos++;
            }
            int n = pos - start;
            if (length + n > line.length) {
                line = Arrays.copyOf(line, Math.max(Math.max(512, line.length * 2), length + n));
            }
            System.arraycopy(buf, start, line, length, n);
            length += n;
            if (pos < lim) {
                pos++;
                number++;
                newline = true;
                return true;
            }
        }
    }

    /** The byte offset of the current line in the file. */
    public long offset() {
        return offset;
    }

    /** The current line's length in bytes, without its newline. */
    public int length() {
        return length;
    }

    /** The current line's number, 1-based. */
    public int number() {
        return number;
    }

    /** Whether the current line ended with a newline (false only for a last line). */
    public boolean newline() {
        return newline;
    }

    /** The current line decoded, surrounding white space removed. */
    public String text() {
        return new String(line, 0, length, StandardCharsets.UTF_8).strip();
    }

    /** Whether the current line, trimmed, starts with {@code <} and ends with {@code >}: one whole element. */
    public boolean looksComplete() {
        int from = first();
        int to = last();
        return from < to && line[from] == '<' && line[to] == '>';
    }

    /** Whether the current line is blank. */
    public boolean blank() {
        return first() > last();
    }

    /** Whether the current line is an element named {@code element} ({@code <element} then a space, / or >). */
    public boolean isElement(String element) {
        int from = first();
        int n = element.length();
        if (from + n + 1 >= length || line[from] != '<') {
            return false;
        }
        for (int i = 0; i < n; i++) {
            if (line[from + 1 + i] != element.charAt(i)) {
                return false;
            }
        }
        byte after = line[from + 1 + n];
        return after == ' ' || after == '/' || after == '>';
    }

    /**
     * The value of attribute {@code name} of the current line, unescaped, found by bytes: the writer
     * escapes every {@code "} inside values, so the first {@code  name="} is the attribute.
     */
    public Optional<String> attribute(String name) {
        int at = find(name);
        if (at < 0) {
            return Optional.empty();
        }
        int end = at;
        while (end < length && line[end] != '"') {
            end++;
        }
        if (end == length) {
            return Optional.empty();
        }
        String raw = new String(line, at, end - at, StandardCharsets.UTF_8);
        return Optional.of(Optional.ofNullable(LineParser.unescape(raw)).orElse(raw));
    }

    /**
     * The raw (still escaped) value of attribute {@code name}, taken from {@code pool} when the same bytes
     * were seen before (markings and transition names repeat: no new string per line). The pool maps a
     * hash of the bytes to the value; a collision is checked byte by byte and then not pooled.
     */
    public Optional<String> rawAttribute(String name, Map<Integer, String> pool) {
        int at = find(name);
        if (at < 0) {
            return Optional.empty();
        }
        int h = attributeHash(name);
        String known = pool.get(h);
        if (known != null && attributeIs(name, known)) {
            return Optional.of(known);
        }
        int end = at;
        while (end < length && line[end] != '"') {
            end++;
        }
        if (end == length) {
            return Optional.empty();
        }
        String raw = new String(line, at, end - at, StandardCharsets.UTF_8);
        if (known == null && pool.size() < 4096) {
            pool.put(h, raw);
        }
        return Optional.of(raw);
    }

    /** An attribute value as written, unescaped (the five entities and character references). */
    public static String unescape(String raw) {
        return Optional.ofNullable(LineParser.unescape(raw)).orElse(raw);
    }

    /** Whether attribute {@code name} is there and its raw (escaped) value is exactly {@code value}, without decoding. */
    public boolean attributeIs(String name, String value) {
        int at = find(name);
        int n = value.length();
        if (at < 0 || at + n >= length || line[at + n] != '"') {
            return false;
        }
        for (int k = 0; k < n; k++) {
            if (line[at + k] != value.charAt(k)) {
                return false;
            }
        }
        return true;
    }

    /** A hash of attribute {@code name}'s raw bytes (0 when absent): a cheap key to look a value up by. */
    public int attributeHash(String name) {
        int at = find(name);
        if (at < 0) {
            return 0;
        }
        int h = 1;
        for (int i = at; i < length && line[i] != '"'; i++) {
            h = 31 * h + line[i];
        }
        return h;
    }

    /** The value of a numeric attribute (plain decimal, as the writer writes {@code time}); NaN when absent. */
    public double number(String name) {
        int at = find(name);
        if (at < 0) {
            return Double.NaN;
        }
        long whole = 0;
        int i = at;
        boolean negative = i < length && line[i] == '-';
        if (negative) {
            i++;
        }
        int digits = 0;
        while (i < length && line[i] >= '0' && line[i] <= '9' && digits < 17) {
            whole = whole * 10 + (line[i++] - '0');
            digits++;
        }
        double value = whole;
        if (i < length && line[i] == '.') {
            i++;
            long frac = 0;
            long scale = 1;
            while (i < length && line[i] >= '0' && line[i] <= '9' && scale < 1_000_000_000_000L) {
                frac = frac * 10 + (line[i++] - '0');
                scale *= 10;
            }
            value += (double) frac / scale;
        }
        if (i >= length || line[i] != '"' || digits == 0) {
            return attribute(name).map(Double::parseDouble).orElse(Double.NaN);
        }
        return negative ? -value : value;
    }

    /** The index just after {@code  name="} in the current line, or -1; the line's attributes are located once. */
    private int find(String name) {
        if (attrCount < 0) {
            locateAttributes();
        }
        int n = name.length();
        outer:
        for (int a = 0; a < attrCount; a++) {
            int from = attrAt[2 * a];
            int value = attrAt[2 * a + 1];
            if (value - 2 - from != n) {
                continue;
            }
            for (int k = 0; k < n; k++) {
                if (line[from + k] != name.charAt(k)) {
                    continue outer;
                }
            }
            return value;
        }
        return -1;
    }

    /** One pass over the start tag: where each attribute's name and value start. */
    private void locateAttributes() {
        attrCount = 0;
        int i = first();
        while (i < length && line[i] != ' ' && line[i] != '>' && line[i] != '/') {
            i++;
        }
        while (i < length && line[i] == ' ') {
            int from = i + 1;
            int eq = from;
            while (eq < length && line[eq] != '=' && line[eq] != ' ' && line[eq] != '>') {
                eq++;
            }
            if (eq + 1 >= length || line[eq] != '=' || line[eq + 1] != '"') {
                return;
            }
            int end = eq + 2;
            while (end < length && line[end] != '"') {
                end++;
            }
            if (end == length) {
                return;
            }
            if (2 * attrCount + 2 > attrAt.length) {
                attrAt = Arrays.copyOf(attrAt, attrAt.length * 2);
            }
            attrAt[2 * attrCount] = from;
            attrAt[2 * attrCount + 1] = eq + 2;
            attrCount++;
            i = end + 1;
        }
    }

    private int first() {
        int i = 0;
        while (i < length && isSpace(line[i])) {
            i++;
        }
        return i;
    }

    private int last() {
        int i = length - 1;
        while (i >= 0 && isSpace(line[i])) {
            i--;
        }
        return i;
    }

    private static boolean isSpace(byte b) {
        return b == ' ' || b == '\t' || b == '\r';
    }

    @Override
    public void close() throws IOException {
        in.close();
    }
}
