package org.robograph.jipc.web;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.dataformat.yaml.YAMLFactory;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Pattern;
import java.util.stream.Stream;

/**
 * What the gateway serves over plain HTTP: the page's files from the jar, the world map converted to JSON
 * once at start, and net files read on demand. Names are checked against a strict pattern, so no path
 * ever leaves the static folder or the nets folder.
 */
final class WebContent {
    private static final String STATIC = "/org/robograph/jipc/web/static/";
    private static final Pattern STATIC_NAME = Pattern.compile("[a-z0-9][a-z0-9_-]{0,63}\\.(html|css|js|svg)");
    private static final Pattern NET_NAME = Pattern.compile("[A-Za-z0-9_][A-Za-z0-9_.-]{0,127}");
    private static final Map<String, String> TYPES = Map.of("html", "text/html; charset=utf-8",
            "css", "text/css; charset=utf-8", "js", "text/javascript; charset=utf-8", "svg", "image/svg+xml",
            "json", "application/json", "xml", "application/xml; charset=utf-8");

    /** One servable file. */
    record Resource(byte[] bytes, String contentType) {
    }

    private final Optional<byte[]> world;
    private final Optional<Path> nets;
    private final Map<String, Optional<Resource>> statics = new ConcurrentHashMap<>();

    private WebContent(Optional<byte[]> world, Optional<Path> nets) {
        this.world = world;
        this.nets = nets;
    }

    static WebContent load(WebConfig config) throws IOException {
        Optional<byte[]> world = Optional.empty();
        if (config.world().isPresent()) {
            Object tree = new ObjectMapper(new YAMLFactory()).readValue(config.world().get().toFile(), Object.class);
            world = Optional.of(new ObjectMapper().writeValueAsBytes(tree));
        }
        if (config.nets().isPresent() && !Files.isDirectory(config.nets().get())) {
            throw new IOException("nets folder " + config.nets().get() + " is not a directory");
        }
        return new WebContent(world, config.nets());
    }

    /** The resource for a request path, if there is one. */
    Optional<Resource> find(String path) throws IOException {
        if (path.equals("/")) {
            path = "/index.html";
        }
        if (path.equals("/world.json")) {
            return world.map(b -> new Resource(b, TYPES.get("json")));
        }
        if (path.equals("/nets/")) {
            return Optional.of(new Resource(new ObjectMapper().writeValueAsBytes(netNames()), TYPES.get("json")));
        }
        if (path.startsWith("/nets/") && nets.isPresent()) {
            return net(path.substring("/nets/".length()));
        }
        String name = path.substring(1);
        if (!STATIC_NAME.matcher(name).matches()) {
            return Optional.empty();
        }
        return statics.computeIfAbsent(name, WebContent::readStatic);
    }

    private static Optional<Resource> readStatic(String name) {
        try (InputStream in = WebContent.class.getResourceAsStream(STATIC + name)) {
            if (in == null) {
                return Optional.empty();
            }
            return Optional.of(new Resource(in.readAllBytes(), TYPES.get(name.substring(name.lastIndexOf('.') + 1))));
        } catch (IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
    }

    private Optional<Resource> net(String file) throws IOException {
        if (!file.endsWith(".net.xml")) {
            return Optional.empty();
        }
        String name = file.substring(0, file.length() - ".net.xml".length());
        if (!NET_NAME.matcher(name).matches()) {
            return Optional.empty();
        }
        for (String candidate : List.of(name + ".net.xml", name + ".xml")) {
            Path p = nets.get().resolve(candidate);
            if (Files.isRegularFile(p)) {
                return Optional.of(new Resource(Files.readAllBytes(p), TYPES.get("xml")));
            }
        }
        return Optional.empty();
    }

    /** Names of the nets in the nets folder (what an operator may start). */
    List<String> netNames() throws IOException {
        if (nets.isEmpty()) {
            return List.of();
        }
        TreeSet<String> names = new TreeSet<>();
        try (Stream<Path> files = Files.list(nets.get())) {
            files.map(p -> p.getFileName().toString()).filter(f -> f.endsWith(".xml"))
                    .map(f -> f.endsWith(".net.xml") ? f.substring(0, f.length() - 8) : f.substring(0, f.length() - 4))
                    .filter(n -> NET_NAME.matcher(n).matches()).forEach(names::add);
        }
        return List.copyOf(names);
    }
}
