package org.robograph.nets.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Spec;

/**
 * Main of the {@code nets} commands: {@code NetsCli validate FILE...}, {@code NetsCli format FILE...}.
 * Exit codes: 0 all good, 1 a net is invalid (or not canonical, for {@code format --check}), 2 usage error.
 */
@Command(name = "robograph",
        mixinStandardHelpOptions = true,
        description = "Task nets: check and format net files (*.net.xml, format version 1).",
        subcommands = {
                ValidateCommand.class,
                FormatCommand.class,
                AnalyzeCommand.class,
                ConvertCommand.class,
                CommandLine.HelpCommand.class,
        })
public final class NetsCli implements Runnable {
    @Spec
    CommandSpec spec;

    @Override
    public void run() {
        throw new CommandLine.ParameterException(spec.commandLine(), "missing command (validate, format, ...)");
    }

    /** The command line, for {@link #main} and for tests that capture its output. */
    public static CommandLine commandLine() {
        return new CommandLine(new NetsCli());
    }

    public static void main(String[] args) {
        System.exit(commandLine().execute(args));
    }
}
