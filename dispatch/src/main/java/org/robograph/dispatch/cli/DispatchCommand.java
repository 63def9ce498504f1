package org.robograph.dispatch.cli;

import java.util.concurrent.Callable;
import picocli.CommandLine.Command;

/** {@code ./robograph dispatch --name r1/dispatch --broker HOST:PORT ...}: a dispatcher on a JIPC broker. */
@Command(name = "dispatch", mixinStandardHelpOptions = true, description = "Run a dispatcher connected to a JIPC broker.")
public final class DispatchCommand implements Callable<Integer> {
    @Override
    public Integer call() {
        System.err.println("robograph dispatch: not available yet");
        return 2;
    }
}
