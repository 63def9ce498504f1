package org.robograph.ide.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.Callable;
import javafx.application.Application;
import org.robograph.ide.app.IdeApplication;
import org.robograph.ide.app.StartOptions;
import org.robograph.ide.playback.OpenTiming;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code ./robograph ide [FILE] [--monitor HOST:PORT] [--play LOG... [--time-open]] [--catalog FILE]}: opens the IDE
 * (or, with {@code --time-open}, only times opening and seeking the logs).
 * Exit codes: 0 closed normally, 1 bad file, 2 no display or bad usage.
 */
@Command(name = "ide", mixinStandardHelpOptions = true,
        description = "The RoboGraph IDE: net editor and play-logger and live monitor.")
public final class IdeCli implements Callable<Integer> {
    @Parameters(arity = "0..1", paramLabel = "FILE", description = "a *.net.xml to open in the editor")
    Path file;

    @Option(names = "--monitor", paramLabel = "HOST:PORT", description = "monitor the dispatchers on this broker "
            + "(as the remembered name, default ide/monitor; token from ROBOGRAPH_TOKEN, else the remembered one)")
    String monitor;

    @Option(names = "--play", paramLabel = "LOG", arity = "1..*", description = "play these *.log.xml (merged on "
            + "one timeline)")
    List<Path> logs = new ArrayList<>();

    @Option(names = "--catalog", paramLabel = "FILE", description = "message catalog JSON for the palette "
            + "(default: the built-in catalog of the standard library's messages)")
    Path catalog;

    @Option(names = "--time-open", description = "with --play: open the logs without a window, seek 200 times "
            + "at random, print the times and exit")
    boolean timeOpen;

    private final PrintWriter out;
    private final PrintWriter err;

    IdeCli(PrintWriter err) {
        this(new PrintWriter(System.out, true), err);
    }

    IdeCli(PrintWriter out, PrintWriter err) {
        this.out = out;
        this.err = err;
    }

    public static void main(String[] args) {
        PrintWriter err = new PrintWriter(System.err, true);
        int code = new CommandLine(new IdeCli(err)).setErr(err).execute(args);
        if (code != 0) {
            System.exit(code);
        }
    }

    @Override
    public Integer call() {
        if (monitor != null && !monitor.matches("[^:\\s]+:\\d{1,5}")) {
            err.println("robograph ide: --monitor wants HOST:PORT, got '" + monitor + "'");
            return 2;
        }
        for (Path log : logs) {
            if (!Files.isRegularFile(log)) {
                err.println("robograph ide: no such log: " + log);
                return 1;
            }
        }
        if (timeOpen) {
            return timeOpen();
        }
        if (file != null && !Files.isRegularFile(file)) {
            err.println("robograph ide: no such file: " + file);
            return 1;
        }
        if (catalog != null && !Files.isRegularFile(catalog)) {
            err.println("robograph ide: no such catalog file: " + catalog);
            return 1;
        }
        StartOptions options = new StartOptions(Optional.ofNullable(file), Optional.ofNullable(monitor), logs,
                Optional.ofNullable(catalog));
        for (String note : notes(options)) {
            err.println(note);
        }
        Optional<String> noDisplay = DisplayCheck.problem(System.getenv(), System.getProperties());
        if (noDisplay.isPresent()) {
            err.println("robograph ide: " + noDisplay.get());
            return 2;
        }
        IdeApplication.configure(options);
        try {
            Application.launch(IdeApplication.class);
        } catch (UnsupportedOperationException | IllegalStateException e) {
            err.println("robograph ide: cannot open a window: " + e.getMessage());
            return 2;
        }
        return 0;
    }

    private int timeOpen() {
        if (logs.isEmpty()) {
            err.println("robograph ide: --time-open wants --play LOG...");
            return 2;
        }
        try {
            out.println(OpenTiming.measure(logs, 200));
            return 0;
        } catch (IOException | RuntimeException e) {
            err.println("robograph ide: cannot open the logs: " + e.getMessage());
            return 1;
        }
    }

    /** What the command line asked for that is not written yet. */
    static List<String> notes(StartOptions options) {
        List<String> out = new ArrayList<>();
        return out;
    }
}
