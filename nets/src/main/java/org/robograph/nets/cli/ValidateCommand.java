package org.robograph.nets.cli;

import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;

import org.robograph.nets.xml.NetFormatException;
import org.robograph.nets.xml.NetReader;
import org.robograph.nets.xml.SourceProblem;

import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code validate FILE|DIR...}: every problem as a gcc-style line on stderr; exit 1 if any file is invalid. */
@Command(name = "validate", mixinStandardHelpOptions = true,
        description = {"Check net files against format version 1: XML, schema, ids, arcs, expressions.",
                "Directories are searched recursively for *.net.xml. Problems are printed as FILE:LINE:COL: message.",
                "Exit 0 when all files are valid, 1 when one is not, 2 on usage errors."})
final class ValidateCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(arity = "1..*", paramLabel = "FILE|DIR", description = "net files or directories of them")
    List<Path> paths;

    @Override
    public Integer call() {
        List<Path> files = NetFiles.expand(spec.commandLine(), paths);
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        int invalid = 0;
        for (Path file : files) {
            try {
                NetReader.check(file).warnings().forEach(w -> err.println(w));
            } catch (NetFormatException e) {
                invalid++;
                e.problems().forEach(p -> err.println(p));
            } catch (UncheckedIOException e) {
                invalid++;
                err.println(new SourceProblem(file.toString(), 1, 1, "cannot read: " + e.getCause().getMessage()));
            }
        }
        if (invalid > 0) {
            err.println(invalid + " of " + files.size() + (files.size() == 1 ? " file" : " files") + " invalid");
            err.flush();
            return 1;
        }
        out.println(files.size() + (files.size() == 1 ? " file" : " files") + " valid");
        out.flush();
        return 0;
    }
}
