package org.robograph.nets.cli;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;

import picocli.CommandLine;

/** Turns command-line arguments into net files: files as given, directories searched for {@code *.net.xml}. */
final class NetFiles {
    static final String SUFFIX = ".net.xml";

    private NetFiles() {
    }

    static List<Path> expand(CommandLine cmd, List<Path> arguments) {
        List<Path> files = new ArrayList<>();
        for (Path argument : arguments) {
            if (Files.isDirectory(argument)) {
                try (Stream<Path> walk = Files.walk(argument)) {
                    walk.filter(p -> p.getFileName().toString().endsWith(SUFFIX) && Files.isRegularFile(p))
                            .sorted().forEach(files::add);
                } catch (IOException | UncheckedIOException e) {
                    throw new CommandLine.ParameterException(cmd, "cannot list " + argument + ": " + e.getMessage());
                }
            } else if (Files.isRegularFile(argument)) {
                files.add(argument);
            } else {
                throw new CommandLine.ParameterException(cmd, "no such file or directory: " + argument);
            }
        }
        if (files.isEmpty()) {
            throw new CommandLine.ParameterException(cmd, "no " + SUFFIX + " files in " + arguments);
        }
        return files;
    }
}
