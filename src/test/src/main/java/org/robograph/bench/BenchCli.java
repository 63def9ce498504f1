package org.robograph.bench;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * {@code ./robograph bench TARGET}: every benchmark of the project behind one command. Each target is
 * a picocli subcommand in this package that prints a human table and, with {@code --json FILE}, JSON.
 */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Run a benchmark and print its numbers.",
        subcommands = {
            // one line per benchmark target; keep sorted
            org.robograph.bench.analysis.AnalysisBench.class,
            org.robograph.bench.broker.BrokerBench.class,
            org.robograph.bench.dispatch.DispatchBench.class,
            org.robograph.bench.fleet.FleetBench.class,
            org.robograph.bench.sim.SimBench.class,
        })
public final class BenchCli implements Runnable {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(System.out);
    }

    public static void main(String[] args) {
        // benchmarks print their own numbers: every component logs at WARN unless told otherwise
        org.robograph.bench.broker.BrokerBench.quietLogs();
        System.exit(new CommandLine(new BenchCli()).execute(args));
    }
}
