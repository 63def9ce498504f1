package org.robograph.dispatch.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * {@code ./robograph dispatch|run|log ARGS}: the launcher passes the subcommand name first.
 * Exit codes: 0 success, 1 the task did not end {@code ok} (or the log is damaged), 2 usage or invalid input.
 */
@Command(name = "robograph", mixinStandardHelpOptions = true,
        description = "Dispatcher, offline runner and log reader.",
        subcommands = {DispatchCommand.class, RunCommand.class, LogCommand.class})
public final class DispatchCli implements Runnable {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(System.err);
    }

    /** The exit code of running {@code args}, with picocli's usage errors as 2. */
    public static int execute(String... args) {
        return new CommandLine(new DispatchCli()).execute(args);
    }

    public static void main(String[] args) {
        if (System.getProperty("logback.configurationFile") == null) {
            System.setProperty("logback.configurationFile", "org/robograph/dispatch/cli/logback-cli.xml");
        }
        System.exit(execute(args));
    }
}
