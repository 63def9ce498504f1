package org.robograph.nets.xml;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.HashMap;
import java.util.HashSet;
import java.util.Map;
import java.util.List;
import java.util.Set;

import org.robograph.nets.model.PetriNet;
import org.robograph.nets.validation.NetProblem;
import org.robograph.nets.validation.NetValidator;

/**
 * Reads net files (format version 1) into validated nets. Reading is hardened (no DTDs, no external
 * entities, bounded size and depth) and strict (unknown elements and attributes are errors); a file is
 * checked against the format's XSD and by {@link NetValidator}, and every problem found is reported
 * with its line and column in one {@link NetFormatException}.
 */
public final class NetReader {
    /** Files larger than this are refused without parsing. */
    public static final int MAX_FILE_BYTES = SecureXml.MAX_BYTES;

    private NetReader() {
    }

    /** Reads and validates {@code file}; problems name the file as given. */
    public static PetriNet read(Path file) {
        String source = file.toString();
        try {
            long size = Files.size(file);
            if (size > MAX_FILE_BYTES) {
                throw tooLarge(source);
            }
            return read(SecureXml.Input.of(Files.readAllBytes(file)), source);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + source + ": " + e.getMessage(), e);
        }
    }

    public static PetriNet read(String xml, String sourceName) {
        if (xml.length() > MAX_FILE_BYTES) {
            throw tooLarge(sourceName);
        }
        return read(SecureXml.Input.of(xml), sourceName);
    }

    /** Reads at most {@link #MAX_FILE_BYTES} from {@code in} (which the caller closes). */
    public static PetriNet read(InputStream in, String sourceName) {
        try {
            byte[] bytes = in.readNBytes(MAX_FILE_BYTES + 1);
            if (bytes.length > MAX_FILE_BYTES) {
                throw tooLarge(sourceName);
            }
            return read(SecureXml.Input.of(bytes), sourceName);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + sourceName + ": " + e.getMessage(), e);
        }
    }

    /** A valid net and the warnings about it (legal, but probably not meant), located like problems. */
    public record Checked(PetriNet net, List<SourceProblem> warnings) {
        public Checked {
            warnings = List.copyOf(warnings);
        }
    }

    /** Like {@link #read(Path)}, also returning {@link NetValidator#warnings(PetriNet) warnings}. */
    public static Checked check(Path file) {
        String source = file.toString();
        try {
            if (Files.size(file) > MAX_FILE_BYTES) {
                throw tooLarge(source);
            }
            return check(SecureXml.Input.of(Files.readAllBytes(file)), source);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read " + source + ": " + e.getMessage(), e);
        }
    }

    private static NetFormatException tooLarge(String source) {
        return new NetFormatException(List.of(new SourceProblem(source, 1, 1,
                "file is larger than " + (MAX_FILE_BYTES >> 20) + " MiB; refused")));
    }

    private static PetriNet read(SecureXml.Input xml, String source) {
        return check(xml, source).net();
    }

    private static Checked check(SecureXml.Input xml, String source) {
        XmlNode root;
        try {
            root = SecureXml.parse(xml);
        } catch (SecureXml.FatalProblem e) {
            throw new NetFormatException(List.of(new SourceProblem(source, e.line, e.column, e.getMessage())));
        }
        if (!root.name.equals("net") || !root.namespace.equals(SecureXml.NAMESPACE)) {
            String found = root.namespace.isEmpty() ? "no namespace" : "namespace '" + root.namespace + "'";
            String message = root.name.equals("net")
                    ? "net: wrong namespace: expected xmlns=\"" + SecureXml.NAMESPACE + "\" (format version 1), found " + found
                    : "root element is '" + root.name + "', expected 'net' in namespace '" + SecureXml.NAMESPACE + "'";
            throw new NetFormatException(List.of(new SourceProblem(source, root.line, root.column, message)));
        }
        NetXmlMapper mapper = new NetXmlMapper();
        PetriNet net = mapper.map(root);
        List<SourceProblem> problems = new ArrayList<>();
        Set<Long> positions = new HashSet<>();
        for (NetXmlMapper.Located p : mapper.problems()) {
            problems.add(new SourceProblem(source, p.line(), p.column(), p.message()));
            positions.add(position(p.line(), p.column()));
        }
        for (NetProblem p : NetValidator.validate(net)) {
            XmlNode at = mapper.locate(p.element(), p.occurrence());
            problems.add(new SourceProblem(source, at.line, at.column, p.message()));
            positions.add(position(at.line, at.column));
        }
        Map<Long, XmlNode> byPosition = new HashMap<>();
        root.visit(n -> {
            byPosition.putIfAbsent(position(n.tagEndLine, n.tagEndColumn), n);
            byPosition.put(position(n.line, n.column), n);
        });
        Set<Long> schemaSeen = new HashSet<>();
        for (SecureXml.SchemaProblem p : SecureXml.schemaProblems(xml)) {
            XmlNode at = byPosition.get(position(p.line(), p.column()));
            int line = at == null ? p.line() : at.line;
            int column = at == null ? p.column() : at.column;
            long where = position(line, column);
            // the checks above say the same thing in the net's own words, and say it once: keep theirs
            if (!positions.contains(where) && schemaSeen.add(where)) {
                String who = at == null ? "" : at.describe() + ": ";
                problems.add(new SourceProblem(source, line, column, who + "schema: " + p.message()));
            }
        }
        if (!problems.isEmpty()) {
            problems.sort(Comparator.comparingInt(SourceProblem::line).thenComparingInt(SourceProblem::column));
            throw new NetFormatException(problems);
        }
        List<SourceProblem> warnings = new ArrayList<>();
        for (NetProblem w : NetValidator.warnings(net)) {
            XmlNode at = mapper.locate(w.element(), w.occurrence());
            warnings.add(new SourceProblem(source, at.line, at.column, "warning: " + w.message()));
        }
        return new Checked(net, warnings);
    }

    private static long position(int line, int column) {
        return ((long) line << 32) | (column & 0xffffffffL);
    }
}
