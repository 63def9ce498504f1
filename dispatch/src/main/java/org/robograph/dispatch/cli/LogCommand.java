package org.robograph.dispatch.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;

/** {@code ./robograph log FILE}: print or summarise a dispatcher log. */
@Command(name = "log", mixinStandardHelpOptions = true, description = "Print or summarise a dispatcher log (*.log.xml).")
public final class LogCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        System.err.println("robograph log: not available yet");
        return 2;
    }
}
