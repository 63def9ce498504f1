package org.robograph.ide.playback;

import java.io.Closeable;
import java.io.IOException;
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
import javax.xml.stream.XMLStreamException;
import org.robograph.dispatch.log.LogDamage;
import org.robograph.dispatch.log.LogLines;
import org.robograph.dispatch.log.LogReader;

/**
 * An index over one or several {@code *.log.xml}: every event (each line but the header and the
 * {@code <net>} definitions) merged on one timeline by time, then file order, each file's own order kept.
 * The index pass scans bytes ({@link LogLines}): per event only its file, byte offset, length, time and
 * {@link EventKind} are kept, and a status line's fields are taken by bytes into the instances'
 * {@link Track}s (marking and variables as JSON text), checkpointed every {@link #CHECKPOINT_EVERY}
 * events. An event's details are parsed only when asked for ({@link #event}); the state at any point is
 * the nearest checkpoint plus the events after it, re-read from the files.
 */
public final class LogIndex implements Closeable {
    public static final int CHECKPOINT_EVERY = 1024;
    private static final int NO_NET = -1;

    private final List<Path> files;
    private final String[] dispatchers;
    private final FileChannel[] channels;
    private final Map<String, String> netXml = new HashMap<>();
    private final List<String> hashes = new ArrayList<>();
    private final List<Replay> checkpoints = new ArrayList<>();
    private final List<String> problems = new ArrayList<>();
    private final List<String> truncated = new ArrayList<>();
    private final Map<Integer, String> pool = new HashMap<>();
    private int count;
    private byte[] fileOf = new byte[1024];
    private long[] offsetOf = new long[1024];
    private int[] lengthOf = new int[1024];
    private int[] hashOf = new int[1024];
    private double[] timeOf = new double[1024];
    private byte[] kindOf = new byte[1024];
    private int[] marked = new int[64];
    private int markedCount;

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
        try {
            for (int f = 0; f < files.size(); f++) {
                channels[f] = FileChannel.open(files.get(f), StandardOpenOption.READ);
                cursors[f] = new Cursor(f, new LogLines(Files.newInputStream(files.get(f))));
                cursors[f].header();
                cursors[f].advance();
            }
            Replay state = new Replay(new LinkedHashMap<>());
            checkpoints.add(state.copy());
            double maxTime = Double.NEGATIVE_INFINITY;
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
                add(next.file, next.lines.offset(), next.lines.length(), next.hash, maxTime, next.kind);
                if (next.kind.ordinal() <= EventKind.OTHER_STATUS.ordinal()) {
                    next.track(state).apply(next.lines, next.hash >= 0 ? hashes.get(next.hash) : null, pool);
                }
                if (count % CHECKPOINT_EVERY == 0) {
                    checkpoints.add(state.copy());
                }
                next.advance();
            }
        } finally {
            for (Cursor c : cursors) {
                if (c != null) {
                    c.lines.close();
                }
            }
        }
    }

    private void add(int file, long offset, int length, int hash, double time, EventKind kind) {
        if (count == offsetOf.length) {
            int n = count * 2;
            fileOf = Arrays.copyOf(fileOf, n);
            offsetOf = Arrays.copyOf(offsetOf, n);
            lengthOf = Arrays.copyOf(lengthOf, n);
            hashOf = Arrays.copyOf(hashOf, n);
            timeOf = Arrays.copyOf(timeOf, n);
            kindOf = Arrays.copyOf(kindOf, n);
        }
        fileOf[count] = (byte) file;
        offsetOf[count] = offset;
        lengthOf[count] = length;
        hashOf[count] = hash;
        timeOf[count] = time;
        kindOf[count] = (byte) kind.ordinal();
        if (kind.marked()) {
            if (markedCount == marked.length) {
                marked = Arrays.copyOf(marked, markedCount * 2);
            }
            marked[markedCount++] = count;
        }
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

    /** What event {@code e} is, known without reading it. */
    public EventKind kind(int e) {
        return EventKind.values()[kindOf[e]];
    }

    /** The events the timeline marks ({@link EventKind#marked()}), in order. */
    public int[] markedEvents() {
        return Arrays.copyOf(marked, markedCount);
    }

    /** The first marked event at or after {@code from}, if any. */
    public Optional<Integer> nextMarked(int from) {
        int i = Arrays.binarySearch(marked, 0, markedCount, from);
        int at = i >= 0 ? i : -i - 1;
        return at < markedCount ? Optional.of(marked[at]) : Optional.empty();
    }

    /** The last marked event before {@code before}, if any. */
    public Optional<Integer> previousMarked(int before) {
        int i = Arrays.binarySearch(marked, 0, markedCount, before);
        int at = (i >= 0 ? i : -i - 1) - 1;
        return at >= 0 ? Optional.of(marked[at]) : Optional.empty();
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

    /** Event {@code e} with every detail, re-read from its file and parsed now. */
    public LogEvent event(int e) {
        String text = new String(bytes(e), StandardCharsets.UTF_8).strip();
        LogReader.Entry l;
        try {
            l = LogReader.parseLine(1, text);
        } catch (XMLStreamException | IllegalArgumentException ex) {
            throw new IllegalStateException("event " + e + " changed on disk: " + ex.getMessage(), ex);
        }
        double own = l.attr("time").map(Double::parseDouble).orElse(timeOf[e]);
        return new LogEvent(e, files.get(fileOf[e]).toString(), dispatchers[fileOf[e]], own, l.element(),
                l.attributes(), l.text());
    }

    /** The instances after the first {@code position} events (0: before any). */
    public Replay replayAt(int position) {
        if (position < 0 || position > count) {
            throw new IndexOutOfBoundsException("position " + position + " of " + count);
        }
        int c = position / CHECKPOINT_EVERY;
        Replay state = checkpoints.get(c).copy();
        int from = c * CHECKPOINT_EVERY;
        Slabs slabs = new Slabs(from, position);
        for (int e = from; e < position; e++) {
            if (isStatus(e)) {
                apply(state, fileOf[e], hashOf[e], LogLines.of(slabs.line(e)));
            }
        }
        return state;
    }

    /** The instances after the first {@code position} events, in order of first appearance. */
    public Map<String, InstanceState> stateAt(int position) {
        return replayAt(position).instances();
    }

    /** Applies event {@code e} to a replay (one step forward). */
    public void step(Replay state, int e) {
        if (isStatus(e)) {
            apply(state, fileOf[e], hashOf[e], LogLines.of(bytes(e)));
        }
    }

    private boolean isStatus(int e) {
        return kindOf[e] <= EventKind.OTHER_STATUS.ordinal();
    }

    private void apply(Replay state, int file, int hash, LogLines status) {
        String id = status.attribute("id").orElse("?");
        state.track(dispatchers[file], id).apply(status, hash >= 0 ? hashes.get(hash) : null, pool);
    }

    private byte[] bytes(int e) {
        return read(fileOf[e], offsetOf[e], lengthOf[e]);
    }

    private byte[] read(int file, long at, int length) {
        ByteBuffer b = ByteBuffer.allocate(length);
        try {
            FileChannel ch = channels[file];
            while (b.hasRemaining()) {
                if (ch.read(b, at + b.position()) < 0) {
                    throw new IOException("file shrank");
                }
            }
        } catch (IOException ex) {
            throw new UncheckedIOException("cannot read " + files.get(file), ex);
        }
        return b.array();
    }

    /** The events of a range read with one read per file instead of one per line. */
    private final class Slabs {
        private final byte[][] slab = new byte[files.size()][];
        private final long[] start = new long[files.size()];

        Slabs(int from, int to) {
            long[] lo = new long[files.size()];
            long[] hi = new long[files.size()];
            Arrays.fill(lo, Long.MAX_VALUE);
            for (int e = from; e < to; e++) {
                int f = fileOf[e];
                lo[f] = Math.min(lo[f], offsetOf[e]);
                hi[f] = Math.max(hi[f], offsetOf[e] + lengthOf[e]);
            }
            for (int f = 0; f < files.size(); f++) {
                if (lo[f] != Long.MAX_VALUE) {
                    start[f] = lo[f];
                    slab[f] = read(f, lo[f], (int) (hi[f] - lo[f]));
                }
            }
        }

        byte[] line(int e) {
            int f = fileOf[e];
            int at = (int) (offsetOf[e] - start[f]);
            return Arrays.copyOfRange(slab[f], at, at + lengthOf[e]);
        }
    }

    /** A JSON array of plain strings, read without a JSON library (the common case); else by Jackson. */
    @SuppressWarnings("unchecked")
    static List<String> marking(String json) {
        if (json.indexOf('\\') >= 0 || !json.startsWith("[") || !json.endsWith("]")) {
            return (List<String>) org.robograph.dispatch.runner.Json.tryRead(json).filter(List.class::isInstance)
                    .orElse(List.of());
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

    /** One file's lines, one event ahead; net definitions are taken in passing. */
    private final class Cursor {
        final int file;
        final LogLines lines;
        final Map<String, Integer> hashByName = new HashMap<>();
        final Map<Integer, Track> trackById = new HashMap<>();
        final LogDamage damage;
        String lastNet;
        int lastNetHash = NO_NET;
        boolean hasLine;
        int hash;
        double time;
        double lastTime;
        EventKind kind;
        boolean done;

        Cursor(int file, LogLines lines) {
            this.file = file;
            this.lines = lines;
            this.damage = new LogDamage(files.get(file).toString());
        }

        /** At the end of its file: what was damaged joins the index's lists. */
        void report() {
            damage.finish();
            problems.addAll(damage.problems());
            damage.truncated().ifPresent(truncated::add);
        }

        void header() throws IOException {
            if (!lines.next()) {
                throw new IOException(files.get(file) + ": empty file, no log header");
            }
            try {
                Map<String, String> h = LogReader.parseHeader(lines.text());
                dispatchers[file] = h.getOrDefault("dispatcher", files.get(file).getFileName().toString());
            } catch (XMLStreamException | IllegalArgumentException e) {
                throw new IOException(files.get(file) + ":1: not a dispatcher log header: " + e.getMessage(), e);
            }
        }

        void advance() throws IOException {
            hasLine = false;
            if (done) {
                return;
            }
            while (lines.next()) {
                if (lines.blank()) {
                    continue;
                }
                if (!lines.looksComplete()) {
                    if (!damage.unreadable(lines.number(), lines.text().length(), lines.newline(),
                            "not one element")) {
                        break;
                    }
                    continue;
                }
                damage.readable(lines.isElement("reopened"));
                if (lines.isElement("net")) {
                    net();
                    continue;
                }
                kind = EventKind.of(lines);
                hash = NO_NET;
                if (kind.ordinal() <= EventKind.OTHER_STATUS.ordinal()) {
                    double t = lines.number("time");
                    if (!Double.isNaN(t)) {
                        lastTime = t;
                    }
                    if (lastNet == null || !lines.attributeIs("net", lastNet)) {
                        lastNet = lines.attribute("net").orElse("");
                        Integer h = hashByName.get(lastNet);
                        lastNetHash = h == null ? NO_NET : h;
                    }
                    hash = lastNetHash;
                }
                time = lastTime;
                hasLine = true;
                return;
            }
            done = true;
            report();
        }

        private void net() {
            LogReader.Entry l;
            try {
                l = LogReader.parseLine(lines.number(), lines.text());
            } catch (XMLStreamException | IllegalArgumentException e) {
                damage.problem(lines.number(), "unreadable net line skipped: " + e.getMessage());
                return;
            }
            String h = l.attr("hash").orElse("");
            netXml.putIfAbsent(h, l.text().orElse(""));
            int idx = hashes.indexOf(h);
            if (idx < 0) {
                hashes.add(h);
                idx = hashes.size() - 1;
            }
            hashByName.put(l.attr("name").orElse(""), idx);
            lastNet = null;
        }

        /** The track of the current status line, found by the id's bytes (the index pass runs on one replay). */
        Track track(Replay state) {
            int h = lines.attributeHash("id");
            Track t = trackById.get(h);
            if (t == null || !lines.attributeIs("id", t.id())) {
                t = state.track(dispatchers[file], lines.attribute("id").orElse("?"));
                trackById.put(h, t);
            }
            return t;
        }
    }
}
