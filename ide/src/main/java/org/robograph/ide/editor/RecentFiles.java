package org.robograph.ide.editor;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** The most recently used net files, newest first, kept in a small text file (one path a line). */
public final class RecentFiles {
    public static final int MAX = 10;
    private final Path store;

    public RecentFiles(Path store) {
        this.store = store;
    }

    /** {@code ~/.robograph/recent-files.txt}, or under {@code -Drobograph.home}. */
    public static RecentFiles inUserHome() {
        String home = System.getProperty("robograph.home", System.getProperty("user.home") + "/.robograph");
        return new RecentFiles(Path.of(home, "recent-files.txt"));
    }

    public List<Path> list() {
        if (!Files.isRegularFile(store)) {
            return List.of();
        }
        try {
            return Files.readAllLines(store, StandardCharsets.UTF_8).stream().filter(l -> !l.isBlank())
                    .map(Path::of).limit(MAX).toList();
        } catch (IOException e) {
            return List.of();
        }
    }

    public List<Path> add(Path file) {
        Path abs = file.toAbsolutePath().normalize();
        List<Path> paths = new ArrayList<>(list());
        paths.remove(abs);
        paths.add(0, abs);
        while (paths.size() > MAX) {
            paths.remove(paths.size() - 1);
        }
        try {
            Files.createDirectories(store.getParent());
            Files.write(store, paths.stream().map(Path::toString).toList(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot remember recent files in " + store, e);
        }
        return paths;
    }
}
