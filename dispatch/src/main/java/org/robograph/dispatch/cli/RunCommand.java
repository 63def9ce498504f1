package org.robograph.dispatch.cli;

import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.PrintWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.concurrent.Callable;
import org.robograph.dispatch.LibraryNetSource;
import org.robograph.dispatch.runner.EventsFile;
import org.robograph.dispatch.runner.InvalidInputException;
import org.robograph.dispatch.runner.Json;
import org.robograph.dispatch.runner.OfflineRunner;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.xml.NetFormatException;
import org.robograph.nets.xml.NetReader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code ./robograph run NET.xml ...}: run a net offline on virtual time. */
@Command(name = "run", mixinStandardHelpOptions = true,
        description = {"Run a net on an in-memory bus in virtual time, fed by an events file, and trace it as JSON lines.",
            "Exit 0 when the net ends ok, 1 when it ends otherwise or has not ended by --until, 2 for usage or invalid input."})
public final class RunCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "NET.xml", description = "the net to run")
    Path netFile;

    @Option(names = "--arg", paramLabel = "NAME=VALUE",
            description = "a parameter; VALUE is read as JSON when it parses as JSON, else as a string (repeatable)")
    List<String> args = new ArrayList<>();

    @Option(names = "--nets", paramLabel = "DIR", description = "a folder of *.net.xml for sub-nets (repeatable)")
    List<Path> netDirs = new ArrayList<>();

    @Option(names = "--events", paramLabel = "FILE.jsonl",
            description = "one event per line: {\"at\": seconds, \"type\": ..., \"from\": ..., \"data\": {...}}")
    Path eventsFile;

    @Option(names = "--until", paramLabel = "SECONDS", description = "stop at this virtual time")
    Double until;

    @Option(names = "--trace", paramLabel = "FILE|-", description = "write the trace here ('-' for standard output)")
    String trace;

    @Option(names = "--scope", paramLabel = "PATTERN", defaultValue = "*",
            description = "the dispatcher's sender scope (default: ${DEFAULT-VALUE})")
    String scope;

    @Override
    public Integer call() {
        PrintWriter err = new PrintWriter(new OutputStreamWriter(System.err, StandardCharsets.UTF_8), true);
        PetriNet net;
        Map<String, Object> argValues;
        List<EventsFile.Line> events;
        LibraryNetSource library;
        try {
            argValues = parseArgs(args);
            net = NetReader.read(netFile);
            library = LibraryNetSource.of(netDirs);
            events = eventsFile == null ? List.of() : EventsFile.read(eventsFile);
            if (until != null && (until < 0 || until.isNaN())) {
                throw new InvalidInputException("--until must be a number of seconds >= 0");
            }
        } catch (NetFormatException e) {
            e.problems().forEach(p -> err.println(p));
            if (e.problems().isEmpty()) {
                err.println(e.getMessage());
            }
            return 2;
        } catch (InvalidInputException | IllegalArgumentException e) {
            err.println("robograph run: " + e.getMessage());
            return 2;
        } catch (IOException e) {
            err.println("robograph run: cannot read " + e.getMessage());
            return 2;
        }
        Writer traceOut = null;
        try {
            if (trace != null) {
                traceOut = trace.equals("-")
                        ? new OutputStreamWriter(System.out, StandardCharsets.UTF_8)
                        : Files.newBufferedWriter(Path.of(trace), StandardCharsets.UTF_8);
            }
            OfflineRunner runner = new OfflineRunner(net, argValues, library, events, Optional.ofNullable(until), scope);
            OfflineRunner.Outcome outcome = runner.run(Optional.ofNullable(traceOut));
            if (outcome.rejected().isPresent()) {
                err.println("robograph run: rejected: " + outcome.rejected().get());
                return 2;
            }
            if (outcome.status().isEmpty()) {
                err.println("robograph run: " + net.name() + " has not ended by t=" + Json.seconds(
                        until != null ? until : outcome.endedAt()));
                return 1;
            }
            err.println("robograph run: " + net.name() + " ended " + outcome.status().get() + " at t="
                    + Json.seconds(outcome.endedAt()) + ", result " + Json.write(outcome.result().orElse(null))
                    + outcome.error().map(e -> ", error: " + e).orElse(""));
            return outcome.ok() ? 0 : 1;
        } catch (IOException e) {
            err.println("robograph run: cannot write trace: " + e.getMessage());
            return 2;
        } finally {
            if (traceOut != null) {
                try {
                    traceOut.flush();
                    if (!trace.equals("-")) {
                        traceOut.close();
                    }
                } catch (IOException e) {
                    err.println("robograph run: cannot write trace: " + e.getMessage());
                }
            }
        }
    }

    /** {@code NAME=VALUE} pairs, VALUE as JSON when it parses, else a string; shared with {@code run --sim}. */
    public static Map<String, Object> parseArgs(List<String> args) {
        Map<String, Object> out = new LinkedHashMap<>();
        for (String a : args) {
            int eq = a.indexOf('=');
            if (eq <= 0) {
                throw new InvalidInputException("--arg must be NAME=VALUE, got '" + a + "'");
            }
            String value = a.substring(eq + 1);
            Optional<Object> json = Json.tryRead(value);
            Object v = json.isEmpty() ? value : json.get() == Json.NULL ? null : json.get();
            out.put(a.substring(0, eq), v);
        }
        return out;
    }
}
