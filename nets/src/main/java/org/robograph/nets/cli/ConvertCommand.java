package org.robograph.nets.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.robograph.nets.model.PetriNet;
import org.robograph.nets.pnml.PnmlException;
import org.robograph.nets.pnml.PnmlReader;
import org.robograph.nets.pnml.PnmlWriter;
import org.robograph.nets.xml.NetFormatException;
import org.robograph.nets.xml.NetReader;
import org.robograph.nets.xml.NetWriter;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code convert IN OUT}: between RoboGraph nets ({@code .net.xml}) and PNML P/T nets ({@code .pnml}), by extension. */
@Command(name = "convert", mixinStandardHelpOptions = true,
        description = {"Convert a net between .net.xml and .pnml (chosen by the file extensions).",
            "RoboGraph's actions, guards, triggers, parameters and variables travel in PNML <toolspecific>.",
            "A PNML net with arc weights or initial markings above 1 has no .net.xml form.",
            "Exit status: 0 converted, 2 invalid input."})
public final class ConvertCommand implements Callable<Integer> {
    @Spec
    picocli.CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "IN")
    Path in;

    @Parameters(index = "1", paramLabel = "OUT")
    Path out;

    @Override
    public Integer call() {
        PrintWriter err = spec.commandLine().getErr();
        boolean fromPnml = isPnml(in);
        boolean toPnml = isPnml(out);
        if (!Files.isRegularFile(in)) {
            err.println("convert: " + in + ": no such file");
            return 2;
        }
        try {
            String text;
            if (fromPnml) {
                var doc = PnmlReader.read(in);
                text = toPnml ? PnmlWriter.write(doc) : NetWriter.write(doc.toPetriNet());
            } else {
                PetriNet net = NetReader.read(in);
                text = toPnml ? PnmlWriter.write(net) : NetWriter.write(net);
            }
            Files.writeString(out, text);
        } catch (NetFormatException e) {
            e.problems().forEach(p -> err.println(p));
            return 2;
        } catch (PnmlException e) {
            e.problems().forEach(p -> err.println(in + ": " + p));
            return 2;
        } catch (IOException | UncheckedIOException e) {
            err.println("convert: " + e.getMessage());
            return 2;
        }
        spec.commandLine().getOut().println("wrote " + out);
        return 0;
    }

    private static boolean isPnml(Path p) {
        return p.getFileName() != null && p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".pnml");
    }
}
