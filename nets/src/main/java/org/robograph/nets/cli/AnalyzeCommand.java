package org.robograph.nets.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.robograph.nets.analysis.AnalysisReport;
import org.robograph.nets.analysis.Analyzer;
import org.robograph.nets.analysis.Limits;
import org.robograph.nets.analysis.ReportFormat;
import org.robograph.nets.library.NetLibrary;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.pnml.PnmlDocument;
import org.robograph.nets.pnml.PnmlException;
import org.robograph.nets.pnml.PnmlReader;
import org.robograph.nets.xml.NetFormatException;
import org.robograph.nets.xml.NetReader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code analyze FILE}: explores a net's reachability graph and reports its properties with shortest
 * firing sequences. Exit 0 when no problem is found, 1 when one is, 2 on invalid input.
 */
@Command(name = "analyze", mixinStandardHelpOptions = true,
        description = {"Reachability analysis of a net (.net.xml or .pnml): states, edges, deadlocks, dead"
                + " transitions, liveness, proper endings, boundedness, races, P-/T-invariants.",
            "Guards and triggers are abstracted as nondeterministic choice.",
            "Exit status: 0 no problem found, 1 a problem found, 2 invalid input."})
public final class AnalyzeCommand implements Callable<Integer> {
    enum SemanticsOption { binary, pt }

    @Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE", description = "a .net.xml or .pnml file")
    Path file;

    @Option(names = "--semantics", paramLabel = "binary|pt",
            description = "binary: the dispatcher's rule (default for .net.xml); pt: place/transition (default for .pnml)")
    SemanticsOption semantics;

    @Option(names = "--json", description = "print JSON instead of a readable report")
    boolean json;

    @Option(names = "--max-states", paramLabel = "N", defaultValue = "10000000",
            description = "stop after N markings (default ${DEFAULT-VALUE}); the result is then incomplete")
    long maxStates;

    @Option(names = "--max-memory", paramLabel = "SIZE", defaultValue = "2G",
            description = "stop before the state store exceeds SIZE (default ${DEFAULT-VALUE}; e.g. 512M)")
    String maxMemory;

    @Option(names = "--threads", paramLabel = "N",
            description = "threads exploring the state space (default: one per processor, at most "
                    + Analyzer.MAX_DEFAULT_THREADS + "); the result is the same for any number")
    int threads = Analyzer.Options.defaultThreads();

    @Option(names = "--library", paramLabel = "DIR",
            description = "folders of library nets for checking sub-net calls (default: the built-in library)")
    List<Path> library = new ArrayList<>();

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        Limits limits;
        try {
            limits = new Limits(maxStates, Limits.parseSize(maxMemory));
            if (threads < 1) {
                throw new IllegalArgumentException("--threads must be at least 1, not " + threads);
            }
        } catch (IllegalArgumentException e) {
            err.println("analyze: " + e.getMessage());
            return 2;
        }
        String name = file.getFileName() == null ? "" : file.getFileName().toString().toLowerCase(Locale.ROOT);
        boolean pnml = name.endsWith(".pnml");
        if (!Files.isRegularFile(file)) {
            err.println("analyze: " + file + ": no such file");
            return 2;
        }
        Analyzer.Options options = new Analyzer.Options(limits, org.robograph.nets.analysis.Invariants.DEFAULT_MAX_ROWS,
                java.util.Optional.empty()).withThreads(threads);
        AnalysisReport report;
        try {
            NetLibrary lib = library.isEmpty() ? NetLibrary.builtIn() : NetLibrary.of(library);
            options = options.withLibrary(lib::find);
            SemanticsOption sem = semantics != null ? semantics : pnml ? SemanticsOption.pt : SemanticsOption.binary;
            if (pnml) {
                PnmlDocument doc = PnmlReader.read(file);
                report = sem == SemanticsOption.pt ? Analyzer.analyzePt(doc.net(), options)
                        : Analyzer.analyzeBinary(doc.toPetriNet(), options);
            } else {
                PetriNet net = NetReader.read(file);
                report = sem == SemanticsOption.pt ? Analyzer.analyzePt(net, options)
                        : Analyzer.analyzeBinary(net, options);
            }
        } catch (NetFormatException e) {
            e.problems().forEach(p -> err.println(p));
            return 2;
        } catch (PnmlException e) {
            e.problems().forEach(p -> err.println(file + ": " + p));
            return 2;
        } catch (UncheckedIOException e) {
            err.println("analyze: " + e.getMessage());
            return 2;
        }
        if (json) {
            try {
                out.println(new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT)
                        .writeValueAsString(ReportFormat.tree(report)));
            } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
                throw new IllegalStateException("report not serialisable", e);
            }
        } else {
            out.print(ReportFormat.text(report));
        }
        out.flush();
        return report.hasProblems() ? 1 : 0;
    }
}
