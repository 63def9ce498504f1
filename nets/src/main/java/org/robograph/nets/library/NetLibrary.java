package org.robograph.nets.library;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.BasicFileAttributes;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.SortedSet;
import java.util.TreeSet;
import java.util.stream.Stream;

import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetFormatException;
import org.robograph.nets.xml.NetReader;
import org.robograph.nets.xml.SourceProblem;

/**
 * Nets by name ({@code net@name}): user folders first (searched recursively for {@code *.net.xml}, in
 * the order given), then the built-in library shipped in this jar. Files are re-read when they change
 * on disk; a broken file is reported in {@link #problems()} and never hides the other nets.
 * Thread-safe.
 */
public final class NetLibrary {
    static final String RESOURCE_DIR = "/org/robograph/nets/library/";
    static final String SUFFIX = ".net.xml";

    private final List<Path> folders;
    private final Map<Path, FileEntry> cache = new HashMap<>();
    private Map<String, FileEntry> byName = Map.of();
    private List<SourceProblem> problems = List.of();

    private NetLibrary(List<Path> folders) {
        this.folders = List.copyOf(folders);
    }

    /** The standard library only (GO_POINT, GO_POINT_SIMPLE, SHOW_POINT, PATROL, ...). */
    public static NetLibrary builtIn() {
        return new NetLibrary(List.of());
    }

    /** {@code folders} (searched first, in order) then the built-in library. */
    public static NetLibrary of(List<Path> folders) {
        for (Path folder : folders) {
            if (!Files.isDirectory(folder)) {
                throw new IllegalArgumentException("net folder " + folder + " is not a directory");
            }
        }
        return new NetLibrary(folders);
    }

    /** The net named {@code netName}, re-read from disk if its file changed since it was last read. */
    public synchronized Optional<PetriNet> find(String netName) {
        refresh();
        FileEntry entry = byName.get(netName);
        if (entry != null) {
            return entry.net;
        }
        return Optional.ofNullable(BuiltIn.NETS.get(netName)).map(b -> b.net);
    }

    /** The raw text of the file that defines {@code netName} (what the dispatcher log records). */
    public synchronized Optional<String> xml(String netName) {
        refresh();
        FileEntry entry = byName.get(netName);
        if (entry != null) {
            return Optional.of(entry.xml);
        }
        return Optional.ofNullable(BuiltIn.NETS.get(netName)).map(b -> b.xml);
    }

    /** Every net name available, folders and built-in. */
    public synchronized SortedSet<String> names() {
        refresh();
        SortedSet<String> names = new TreeSet<>(BuiltIn.NETS.keySet());
        names.addAll(byName.keySet());
        return Collections.unmodifiableSortedSet(names);
    }

    /** Problems of the folder files as they are now: broken files, nets defined twice. */
    public synchronized List<SourceProblem> problems() {
        refresh();
        return problems;
    }

    private void refresh() {
        if (folders.isEmpty()) {
            return;
        }
        List<Path> files = new ArrayList<>();
        for (Path folder : folders) {
            try (Stream<Path> walk = Files.walk(folder)) {
                walk.filter(p -> p.getFileName().toString().endsWith(SUFFIX) && Files.isRegularFile(p))
                        .sorted().forEach(files::add);
            } catch (IOException | UncheckedIOException e) {
                // a folder that vanished has no nets; its files drop out below
            }
        }
        cache.keySet().retainAll(files);
        Map<String, FileEntry> names = new LinkedHashMap<>();
        List<SourceProblem> found = new ArrayList<>();
        for (Path file : files) {
            FileEntry entry = load(file);
            found.addAll(entry.problems);
            entry.net.ifPresent(net -> {
                FileEntry first = names.putIfAbsent(net.name(), entry);
                if (first != null) {
                    found.add(new SourceProblem(file.toString(), 1, 1, "net '" + net.name()
                            + "' is also defined in " + first.file + ", which is used"));
                }
            });
        }
        byName = names;
        problems = List.copyOf(found);
    }

    private FileEntry load(Path file) {
        FileEntry cached = cache.get(file);
        BasicFileAttributes attributes;
        try {
            attributes = Files.readAttributes(file, BasicFileAttributes.class);
        } catch (IOException e) {
            return FileEntry.broken(file, null, -1, "",
                    new SourceProblem(file.toString(), 1, 1, "cannot read: " + e.getMessage()));
        }
        if (cached != null && cached.modified.equals(attributes.lastModifiedTime())
                && cached.size == attributes.size()) {
            return cached;
        }
        FileEntry entry;
        try {
            String xml = Files.readString(file, StandardCharsets.UTF_8);
            try {
                PetriNet net = NetReader.read(xml, file.toString());
                entry = new FileEntry(file, attributes.lastModifiedTime(), attributes.size(), xml, Optional.of(net),
                        List.of());
            } catch (NetFormatException e) {
                entry = new FileEntry(file, attributes.lastModifiedTime(), attributes.size(), xml, Optional.empty(),
                        e.problems());
            }
        } catch (IOException | UncheckedIOException e) {
            entry = FileEntry.broken(file, attributes.lastModifiedTime(), attributes.size(), "",
                    new SourceProblem(file.toString(), 1, 1, "cannot read: " + e.getMessage()));
        }
        cache.put(file, entry);
        return entry;
    }

    private record FileEntry(Path file, FileTime modified, long size, String xml, Optional<PetriNet> net,
                             List<SourceProblem> problems) {
        static FileEntry broken(Path file, FileTime modified, long size, String xml, SourceProblem problem) {
            return new FileEntry(file, modified == null ? FileTime.fromMillis(0) : modified, size, xml,
                    Optional.empty(), List.of(problem));
        }
    }

    private record Resource(String xml, PetriNet net) {
    }

    /** The jar's library, read once; a broken built-in net is a packaging bug. */
    private static final class BuiltIn {
        static final Map<String, Resource> NETS = load();

        private static Map<String, Resource> load() {
            Map<String, Resource> nets = new LinkedHashMap<>();
            for (String file : index()) {
                String xml = resource(file);
                PetriNet net = NetReader.read(xml, file);
                if (nets.putIfAbsent(net.name(), new Resource(xml, net)) != null) {
                    throw new IllegalStateException("built-in net '" + net.name() + "' is defined twice");
                }
            }
            return Collections.unmodifiableMap(nets);
        }

        private static List<String> index() {
            return resource("index.txt").lines().map(String::strip)
                    .filter(l -> !l.isEmpty() && !l.startsWith("#")).toList();
        }

        private static String resource(String name) {
            try (InputStream in = NetLibrary.class.getResourceAsStream(RESOURCE_DIR + name)) {
                if (in == null) {
                    throw new IllegalStateException("built-in library file " + RESOURCE_DIR + name + " is missing");
                }
                return new String(in.readAllBytes(), StandardCharsets.UTF_8);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
    }
}
