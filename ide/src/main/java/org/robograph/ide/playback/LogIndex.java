package org.robograph.ide.playback;

import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.runner.Json;

/**
 * An index over one or several {@code *.log.xml}: every event (each line but the header and the
 * {@code <net>} definitions) merged on one timeline by time, then file order, each file's own order kept.
 * Per event only its file, byte offset, length and time are kept; the instances' state (marking,
 * variables, state) is checkpointed every {@link #CHECKPOINT_EVERY} events, and the state at any point is
 * the nearest checkpoint before it plus the events after it, re-read from the file.
 */
public final class LogIndex implements Closeable {
    public static final int CHECKPOINT_EVERY = 1024;

    private final List<Path> files;
    private final String[] dispatchers;
    private final FileChannel[] channels;
    private final Map<String, String> netXml = new HashMap<>();
    private final List<String> hashes = new ArrayList<>();
    private final List<Map<String, InstanceState>> checkpoints = new ArrayList<>();
    private final List<String> problems = new ArrayList<>();
    private final List<String> truncated = new ArrayList<>();
    private int count;
    private byte[] fileOf = new byte[1024];
    private long[] offsetOf = new long[1024];
    private int[] lengthOf = new int[1024];
    private int[] hashOf = new int[1024];
    private double[] timeOf = new double[1024];

    private LogIndex(List<Path> files) {
        this.files = List.copyOf(files);
        this.dispatchers = new String[files.size()];
        this.channels = new FileChannel[files.size()];
    }

    /** Reads every file once: builds the index and the checkpoints. */
    public static LogIndex open(List<Path> files) throws IOException {
        if (files.isEmpty() || files.size() > 127) {
            throw new IllegalArgumentException("give 1 to 127 log files, got " + files.size());
        }
        LogIndex index = new LogIndex(files);
        try {
            index.build();
        } catch (IOException | RuntimeException e) {
            index.close();
            throw e;
        }
        return index;
    }

    private void build() throws IOException {
        Cursor[] cursors = new Cursor[files.size()];
        for (int f = 0; f < files.size(); f++) {
            channels[f] = FileChannel.open(files.get(f), StandardOpenOption.READ);
            cursors[f] = new Cursor(f, Files.newInputStream(files.get(f)));
            cursors[f].header();
            cursors[f].advance();
        }
        Map<String, InstanceState> state = new LinkedHashMap<>();
        checkpoints.add(Map.copyOf(state));
        double maxTime = Double.NEGATIVE_INFINITY;
        try {
            while (true) {
                Cursor next = null;
                for (Cursor c : cursors) {
                    if (c.hasLine && (next == null || c.time < next.time)) {
                        next = c;
                    }
                }
                if (next == null) {
                    break;
                }
                maxTime = Math.max(maxTime, next.time);
                add(next.file, next.offset, next.length, next.hash, maxTime);
                if (next.parsed != null) {
                    apply(state, next.file, next.hash, next.parsed);
                }
                if (count % CHECKPOINT_EVERY == 0) {
                    checkpoints.add(new LinkedHashMap<>(state));
                }
                next.advance();
            }
        } finally {
            for (Cursor c : cursors) {
                c.in.close();
            }
        }
    }

    private void add(int file, long offset, int length, int hash, double time) {
        if (count == offsetOf.length) {
            int n = count * 2;
            fileOf = Arrays.copyOf(fileOf, n);
            offsetOf = Arrays.copyOf(offsetOf, n);
            lengthOf = Arrays.copyOf(lengthOf, n);
            hashOf = Arrays.copyOf(hashOf, n);
            timeOf = Arrays.copyOf(timeOf, n);
        }
        fileOf[count] = (byte) file;
        offsetOf[count] = offset;
        lengthOf[count] = length;
        hashOf[count] = hash;
        timeOf[count] = time;
        count++;
    }

    public int size() {
        return count;
    }

    public List<Path> files() {
        return files;
    }

    /** Unreadable lines (skipped) with file and line number. */
    public List<String> problems() {
        return List.copyOf(problems);
    }

    /** Truncated last lines skipped (a crash while writing), one note per file. */
    public List<String> truncated() {
        return List.copyOf(truncated);
    }

    /** The time of event {@code e} on the merged timeline (never decreasing). */
    public double time(int e) {
        return timeOf[e];
    }

    public double endTime() {
        return count == 0 ? 0 : timeOf[count - 1];
    }

    /** How many events happen at or before {@code time}: the position to seek to. */
    public int positionAt(double time) {
        int lo = 0;
        int hi = count;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (timeOf[mid] <= time) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** The canonical XML of a net stored in the logs, by hash. */
    public Optional<String> netXml(String hash) {
        return Optional.ofNullable(netXml.get(hash));
    }

    /** Event {@code e} with every detail, re-read from its file. */
    public LogEvent event(int e) {
        String text = line(e);
        LogLine l = LogLine.parse(text).orElseThrow(() -> new IllegalStateException("event " + e + " changed on disk"));
        double own = l.attr("time").map(Double::parseDouble).orElse(timeOf[e]);
        return new LogEvent(e, files.get(fileOf[e]).toString(), dispatchers[fileOf[e]], own, l.element(),
                l.attributes(), l.text());
    }

    /**
     * The instances after the first {@code position} events (0: before any), in order of first
     * appearance: a copy of the nearest checkpoint with the events after it applied.
     */
    public Map<String, InstanceState> stateAt(int position) {
        if (position < 0 || position > count) {
            throw new IndexOutOfBoundsException("position " + position + " of " + count);
        }
        int c = position / CHECKPOINT_EVERY;
        Map<String, InstanceState> state = new LinkedHashMap<>(checkpoints.get(c));
        for (int e = c * CHECKPOINT_EVERY; e < position; e++) {
            applyEvent(state, e);
        }
        return state;
    }

    /** Applies event {@code e} to a state (one step forward). */
    public void applyEvent(Map<String, InstanceState> state, int e) {
        if (hashOf[e] == -2) {
            return;
        }
        LogLine.parse(line(e)).ifPresent(l -> apply(state, fileOf[e], hashOf[e], l));
    }

    private String line(int e) {
        ByteBuffer b = ByteBuffer.allocate(lengthOf[e]);
        try {
            FileChannel ch = channels[fileOf[e]];
            long at = offsetOf[e];
            while (b.hasRemaining()) {
                if (ch.read(b, at + b.position()) < 0) {
                    throw new IOException("file shrank");
                }
            }
        } catch (IOException ex) {
            throw new UncheckedIOException("cannot read " + files.get(fileOf[e]), ex);
        }
        return new String(b.array(), StandardCharsets.UTF_8).strip();
    }

    private void apply(Map<String, InstanceState> state, int file, int hash, LogLine l) {
        String id = l.attr("id").orElse("?");
        String key = dispatchers[file] + " " + id;
        InstanceState before = state.get(key);
        String kind = l.attr("kind").orElse("?");
        String s = switch (kind) {
            case "started", "resumed", "fired" -> "running";
            case "ended" -> "ended:" + l.attr("status").orElse("?");
            default -> kind;
        };
        Map<String, Object> vars = new LinkedHashMap<>(before == null ? Map.of() : before.vars());
        l.attr("vars").ifPresent(v -> vars.putAll(Json.readMap(v)));
        Optional<String> fired = kind.equals("fired") ? l.attr("transition")
                : before == null || kind.equals("started") ? Optional.empty() : before.lastFired();
        String h = hash >= 0 ? hashes.get(hash) : before == null ? "" : before.hash();
        state.put(key, new InstanceState(dispatchers[file], id, l.attr("net").orElse("?"), h, s,
                marking(l.attr("marking").orElse("[]")), vars, fired));
    }

    /** A JSON array of plain strings, read without a JSON library (the common case); else by Jackson. */
    @SuppressWarnings("unchecked")
    static List<String> marking(String json) {
        if (json.indexOf('\\') >= 0 || !json.startsWith("[") || !json.endsWith("]")) {
            return (List<String>) Json.tryRead(json).filter(List.class::isInstance).orElse(List.of());
        }
        List<String> out = new ArrayList<>(4);
        int i = 1;
        while (true) {
            int q = json.indexOf('"', i);
            if (q < 0) {
                return out;
            }
            int end = json.indexOf('"', q + 1);
            out.add(json.substring(q + 1, end));
            i = end + 1;
        }
    }

    static String formatTime(double t) {
        return t == Math.rint(t) && Math.abs(t) < 1e15 ? (long) t + "s" : String.format(java.util.Locale.ROOT, "%.3fs", t);
    }

    @Override
    public void close() {
        for (FileChannel c : channels) {
            if (c != null) {
                try {
                    c.close();
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            }
        }
    }

    /** Reads one file line by line, tracking byte offsets; net definitions are taken in passing. */
    private final class Cursor {
        final int file;
        final InputStream in;
        final byte[] buf = new byte[1 << 16];
        int pos;
        int lim;
        long bufStart;
        byte[] line = new byte[512];
        int lineNo;
        final Map<String, Integer> hashByName = new HashMap<>();
        boolean hasLine;
        long offset;
        int length;
        int hash;
        double time;
        double lastTime;
        LogLine parsed;

        Cursor(int file, InputStream in) {
            this.file = file;
            this.in = in;
        }

        void header() throws IOException {
            if (!readLine()) {
                throw new IOException(files.get(file) + ": empty file, no log header");
            }
            String h = new String(line, 0, length, StandardCharsets.UTF_8);
            if (!h.contains("<dispatcher-log")) {
                throw new IOException(files.get(file) + ":1: not a dispatcher log header");
            }
            dispatchers[file] = LogLine.quickAttr(h, "dispatcher").orElse(files.get(file).getFileName().toString());
        }

        void advance() throws IOException {
            hasLine = false;
            while (readLine()) {
                String s = new String(line, 0, length, StandardCharsets.UTF_8).strip();
                if (s.isEmpty()) {
                    continue;
                }
                if (!s.endsWith(">") || !s.startsWith("<")) {
                    if (!lastHadNewline) {
                        truncated.add(files.get(file) + ":" + lineNo + ": truncated last line (" + s.length()
                                + " characters) skipped");
                    } else {
                        problems.add(files.get(file) + ":" + lineNo + ": unreadable line skipped");
                    }
                    continue;
                }
                String element = LogLine.elementOf(s);
                if (element.equals("net")) {
                    LogLine l = LogLine.parse(s).orElse(null);
                    if (l == null) {
                        problems.add(files.get(file) + ":" + lineNo + ": unreadable net line skipped");
                        continue;
                    }
                    String h = l.attr("hash").orElse("");
                    netXml.putIfAbsent(h, l.text().orElse(""));
                    int idx = hashes.indexOf(h);
                    if (idx < 0) {
                        hashes.add(h);
                        idx = hashes.size() - 1;
                    }
                    hashByName.put(l.attr("name").orElse(""), idx);
                    continue;
                }
                hash = -2;
                parsed = null;
                if (element.equals("status")) {
                    parsed = LogLine.parse(s).orElse(null);
                    if (parsed == null) {
                        problems.add(files.get(file) + ":" + lineNo + ": unreadable status line skipped");
                        continue;
                    }
                    String t = parsed.attributes().get("time");
                    lastTime = t == null ? lastTime : Double.parseDouble(t);
                    Integer h = hashByName.get(parsed.attributes().getOrDefault("net", ""));
                    hash = h == null ? -1 : h;
                }
                time = lastTime;
                hasLine = true;
                return;
            }
        }

        boolean lastHadNewline;

        /** The next line into {@link #line}; sets {@link #offset} and {@link #length}. */
        private boolean readLine() throws IOException {
            offset = bufStart + pos;
            length = 0;
            lastHadNewline = false;
            while (true) {
                if (pos == lim) {
                    bufStart += lim;
                    pos = 0;
                    lim = Math.max(0, in.read(buf));
                    if (lim == 0) {
                        if (length > 0) {
                            lineNo++;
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
                    line = Arrays.copyOf(line, Math.max(line.length * 2, length + n));
                }
                System.arraycopy(buf, start, line, length, n);
                length += n;
                if (pos < lim) {
                    pos++;
                    lineNo++;
                    lastHadNewline = true;
                    return true;
                }
            }
        }
    }
}
