package org.robograph.dispatch.log;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.Reader;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.function.Consumer;
import javax.xml.stream.XMLInputFactory;
import javax.xml.stream.XMLStreamConstants;
import javax.xml.stream.XMLStreamException;
import javax.xml.stream.XMLStreamReader;
import org.robograph.dispatch.runner.Json;

/**
 * Streams a {@code *.log.xml}, one entry per line, without loading the file. A last line without its
 * newline that does not parse (a crash while writing) is skipped and reported as truncated, as is a
 * line cut short before a {@code reopened} marker; any other unreadable line is a problem with its line
 * number. Works on a file that is still being written.
 */
public final class LogReader {
    private static final XMLInputFactory XML = XMLInputFactory.newFactory();

    static {
        XML.setProperty(XMLInputFactory.SUPPORT_DTD, false);
        XML.setProperty(XMLInputFactory.IS_SUPPORTING_EXTERNAL_ENTITIES, false);
        XML.setProperty(XMLInputFactory.IS_COALESCING, true);
    }

    /** One line of the log: its element name, attributes and text (a net's XML, a log line). */
    public record Entry(int line, String element, Map<String, String> attributes, Optional<String> text) {
        public Optional<String> attr(String name) {
            return Optional.ofNullable(attributes.get(name));
        }

        /** An attribute holding JSON ({@code data}, {@code vars}, {@code marking}, {@code result}), read. */
        public Optional<Object> json(String name) {
            return attr(name).map(v -> Json.tryRead(v).map(x -> x == Json.NULL ? null : x).orElse(v));
        }
    }

    /** What a read found: the header, how many entries, problems with line numbers, and a truncated tail. */
    public record Result(Map<String, String> header, long entries, List<String> problems, Optional<String> truncated) {
        public boolean damaged() {
            return !problems.isEmpty();
        }
    }

    private LogReader() {
    }

    public static Result read(Path file, Consumer<Entry> consumer) throws IOException {
        try (LogLines lines = new LogLines(Files.newInputStream(file))) {
            Session s = new Session(file.toString(), consumer);
            while (lines.next() && s.accept(lines.number(), lines.text(), lines.newline())) {
                // accept says when to stop
            }
            return s.finish();
        }
    }

    public static Result read(Reader source, String name, Consumer<Entry> consumer) throws IOException {
        BufferedReader in = source instanceof BufferedReader b ? b : new BufferedReader(source);
        Session s = new Session(name, consumer);
        int lineNo = 0;
        StringBuilder line = new StringBuilder();
        while (true) {
            line.setLength(0);
            boolean newline = false;
            int c;
            while ((c = in.read()) != -1) {
                if (c == '\n') {
                    newline = true;
                    break;
                }
                line.append((char) c);
            }
            if (c == -1 && line.length() == 0) {
                break;
            }
            lineNo++;
            if (!s.accept(lineNo, line.toString().strip(), newline)) {
                break;
            }
        }
        return s.finish();
    }

    /**
     * One line parsed: the writer's own one-line form ({@code <el a="v" .../>} or {@code <el ...>text</el>})
     * by hand, anything else by StAX; an exception says why the line is not one element.
     */
    public static Entry parseLine(int lineNo, String text) throws XMLStreamException {
        Entry fast = LineParser.parse(lineNo, text);
        return fast != null ? fast : parseStax(lineNo, text);
    }

    /** What one read has seen so far: the header, and the damage by {@link LogDamage}'s rules. */
    private static final class Session {
        private final String name;
        private final Consumer<Entry> consumer;
        private final LogDamage damage;
        private Map<String, String> header = Map.of();
        private long entries;
        private boolean first = true;
        private boolean failed;

        Session(String name, Consumer<Entry> consumer) {
            this.name = name;
            this.consumer = consumer;
            this.damage = new LogDamage(name);
        }

        /** Takes one line (stripped); false when reading must stop. */
        boolean accept(int lineNo, String text, boolean newline) {
            if (text.isEmpty()) {
                return true;
            }
            if (first) {
                first = false;
                try {
                    header = parseHeader(text);
                } catch (XMLStreamException | IllegalArgumentException e) {
                    damage.problem(lineNo, "not a dispatcher log header: " + e.getMessage());
                    failed = true;
                    return false;
                }
                return true;
            }
            Entry entry;
            try {
                entry = parseLine(lineNo, text);
            } catch (XMLStreamException | IllegalArgumentException e) {
                return damage.unreadable(lineNo, text.length(), newline, e.getMessage());
            }
            damage.readable(entry.element().equals("reopened"));
            entries++;
            consumer.accept(entry);
            return true;
        }

        Result finish() {
            if (failed) {
                return new Result(Map.of(), 0, damage.problems(), Optional.empty());
            }
            damage.finish();
            List<String> problems = new ArrayList<>(damage.problems());
            if (first) {
                problems.add(name + ": empty file, no log header");
            }
            return new Result(header, entries, problems, damage.truncated());
        }
    }

    /** The attributes of a log's first line; an exception says why it is not a dispatcher log header. */
    public static Map<String, String> parseHeader(String text) throws XMLStreamException {
        XMLStreamReader x = XML.createXMLStreamReader(new StringReader(text));
        try {
            while (x.hasNext()) {
                if (x.next() == XMLStreamConstants.START_ELEMENT) {
                    if (!x.getLocalName().equals(LogFormat.ROOT) || !LogFormat.NAMESPACE.equals(x.getNamespaceURI())) {
                        throw new IllegalArgumentException("root is " + x.getName() + ", not " + LogFormat.ROOT);
                    }
                    return attributes(x);
                }
            }
        } finally {
            x.close();
        }
        throw new IllegalArgumentException("no root element");
    }

    static Entry parseStax(int lineNo, String text) throws XMLStreamException {
        XMLStreamReader x = XML.createXMLStreamReader(new StringReader(text));
        try {
            String element = null;
            Map<String, String> attrs = Map.of();
            StringBuilder body = null;
            int depth = 0;
            while (x.hasNext()) {
                int ev = x.next();
                if (ev == XMLStreamConstants.START_ELEMENT) {
                    if (depth++ > 0) {
                        throw new IllegalArgumentException("nested element <" + x.getLocalName() + ">");
                    }
                    element = x.getLocalName();
                    attrs = attributes(x);
                } else if (ev == XMLStreamConstants.CHARACTERS || ev == XMLStreamConstants.CDATA) {
                    if (body == null) {
                        body = new StringBuilder();
                    }
                    body.append(x.getText());
                } else if (ev == XMLStreamConstants.END_ELEMENT) {
                    depth--;
                }
            }
            if (element == null || depth != 0) {
                throw new IllegalArgumentException("incomplete element");
            }
            return new Entry(lineNo, element, attrs, Optional.ofNullable(body).map(StringBuilder::toString));
        } finally {
            x.close();
        }
    }

    private static Map<String, String> attributes(XMLStreamReader x) {
        Map<String, String> m = new LinkedHashMap<>();
        for (int i = 0; i < x.getAttributeCount(); i++) {
            m.put(x.getAttributeLocalName(i), x.getAttributeValue(i));
        }
        return m;
    }
}
