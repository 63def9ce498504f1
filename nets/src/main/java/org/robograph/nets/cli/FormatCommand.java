package org.robograph.nets.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;

import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetFormatException;
import org.robograph.nets.xml.NetReader;
import org.robograph.nets.xml.NetWriter;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code format [--check] FILE...}: rewrites valid nets in the canonical form; invalid ones are left alone. */
@Command(name = "format", mixinStandardHelpOptions = true,
        description = {"Rewrite net files in place in the canonical form (comments are not kept).",
                "Invalid files are reported and left unchanged.",
                "Exit 0 when all files are (now) canonical, 1 when one is invalid or, with --check, not canonical, 2 on usage errors."})
final class FormatCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--check", description = "only report files that are not in the canonical form")
    boolean check;

    @Parameters(arity = "1..*", paramLabel = "FILE|DIR", description = "net files or directories of them")
    List<Path> paths;

    @Override
    public Integer call() {
        List<Path> files = NetFiles.expand(spec.commandLine(), paths);
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        int failed = 0;
        for (Path file : files) {
            try {
                String text = Files.readString(file, StandardCharsets.UTF_8);
                PetriNet net = NetReader.read(text, file.toString());
                String canonical = NetWriter.write(net);
                if (canonical.equals(text)) {
                    continue;
                }
                if (check) {
                    failed++;
                    err.println(file + ": not in canonical form (run: robograph format " + file + ")");
                } else {
                    NetWriter.write(net, file);
                    out.println("formatted " + file);
                }
            } catch (NetFormatException e) {
                failed++;
                e.problems().forEach(p -> err.println(p));
            } catch (IOException | UncheckedIOException e) {
                failed++;
                err.println(file + ":1:1: cannot read or write: " + e.getMessage());
            }
        }
        out.flush();
        err.flush();
        return failed > 0 ? 1 : 0;
    }
}
