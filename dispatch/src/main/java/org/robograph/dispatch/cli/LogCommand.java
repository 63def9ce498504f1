package org.robograph.dispatch.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.Callable;
import org.robograph.dispatch.log.LogReader;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/** {@code ./robograph log FILE}: print or summarise a dispatcher log. */
@Command(name = "log", mixinStandardHelpOptions = true,
        description = {"Print or summarise a dispatcher log (*.log.xml), also while it is being written.",
            "Exit 0 when it reads (a truncated last line is reported, not an error), 1 when a line is damaged,"
                + " 2 for usage or a file that is not a log."})
public final class LogCommand implements Callable<Integer> {
    @Parameters(index = "0", paramLabel = "FILE")
    Path file;

    @Option(names = "--summary", description = "counts, nets and how each instance ended, instead of every line")
    boolean summary;

    @Option(names = "--nets", description = "also print the XML of each net recorded in the log")
    boolean nets;

    @Override
    public Integer call() {
        PrintStream out = new PrintStream(System.out, true, StandardCharsets.UTF_8);
        PrintStream err = new PrintStream(System.err, true, StandardCharsets.UTF_8);
        Map<String, Integer> counts = new TreeMap<>();
        Map<String, String> netNames = new LinkedHashMap<>();
        Map<String, String> outcomes = new LinkedHashMap<>();
        LogReader.Result result;
        try {
            result = LogReader.read(file, e -> {
                counts.merge(e.element().equals("status") ? "status " + e.attr("kind").orElse("?") : e.element(), 1, Integer::sum);
                if (e.element().equals("net")) {
                    netNames.put(e.attr("hash").orElse("?"), e.attr("name").orElse("?"));
                }
                if (e.element().equals("status") && e.attr("kind").orElse("").equals("ended")) {
                    outcomes.put(e.attr("id").orElse("?"), e.attr("net").orElse("?") + " " + e.attr("status").orElse("?")
                            + " result " + e.attr("result").orElse("null") + e.attr("error").map(x -> " error: " + x).orElse(""));
                }
                if (!summary) {
                    out.println(describe(e, nets));
                }
            });
        } catch (IOException e) {
            err.println("robograph log: cannot read " + file + ": " + e.getMessage());
            return 2;
        }
        if (result.header().isEmpty()) {
            result.problems().forEach(err::println);
            return 2;
        }
        if (summary) {
            out.println("dispatcher " + result.header().getOrDefault("dispatcher", "?") + ", opened "
                    + result.header().getOrDefault("opened", "?") + ", part " + result.header().getOrDefault("part", "1")
                    + ", " + result.entries() + " entries");
            counts.forEach((k, v) -> out.println("  " + k + ": " + v));
            out.println("nets:");
            netNames.forEach((h, n) -> out.println("  " + n + " " + h));
            out.println("ended:");
            outcomes.forEach((id, o) -> out.println("  " + id + " " + o));
        }
        result.truncated().ifPresent(t -> err.println("robograph log: " + t));
        result.problems().forEach(err::println);
        return result.damaged() ? 1 : 0;
    }

    static String describe(LogReader.Entry e, boolean withNetXml) {
        Map<String, String> a = e.attributes();
        return switch (e.element()) {
            case "status" -> "#" + a.get("seq") + " t=" + a.get("time") + " " + a.get("kind") + " " + a.get("id")
                    + " (" + a.get("net") + ")" + (a.containsKey("transition") ? " " + a.get("transition") : "")
                    + " marking=" + a.get("marking") + (a.containsKey("vars") ? " vars=" + a.get("vars") : "")
                    + (a.containsKey("status") ? " status=" + a.get("status") + " result=" + a.get("result") : "")
                    + (a.containsKey("error") ? " error=" + a.get("error") : "");
            case "sent" -> "  -> " + a.get("type") + (a.containsKey("to") ? " to " + a.get("to") : "")
                    + (a.containsKey("id") ? " by " + a.get("id") : "") + " " + a.get("data");
            case "received" -> "  <- " + a.get("type") + " from " + a.get("from") + " " + a.get("data");
            case "rejected" -> "  rejected " + a.get("request") + " " + a.get("id") + " from " + a.get("from") + ": " + a.get("reason");
            case "log" -> "  log " + a.get("id") + ": " + e.text().orElse("");
            case "net" -> "net " + a.get("name") + " " + a.get("hash") + (withNetXml ? "\n" + e.text().orElse("") : "");
            default -> e.element() + " " + a;
        };
    }
}
