package org.robograph.ide.editor;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.DispatcherListener;
import org.robograph.dispatch.NetSource;
import org.robograph.dispatch.StatusEvent;
import org.robograph.dispatch.engine.NetInstance;
import org.robograph.dispatch.engine.StatusKind;
import org.robograph.dispatch.runner.EventsFile;
import org.robograph.dispatch.runner.OfflineRunner;
import org.robograph.nets.model.PetriNet;

/**
 * "Offline run": the net as edited, run by dispatch's {@link OfflineRunner} on an events file (virtual
 * time, no broker), giving the transitions the top-level instance fired, in order (to animate on the
 * canvas), the outcome and the runner's trace text.
 */
public final class OfflineRun {
    /** What the run gave: its one-line summary, the top-level firing sequence and the trace. */
    public record Result(String summary, List<String> fired, String trace) {
        public Result {
            fired = List.copyOf(fired);
        }
    }

    private OfflineRun() {
    }

    public static Result run(PetriNet net, Map<String, Object> args, NetSource library, Path events) throws IOException {
        List<EventsFile.Line> lines = EventsFile.read(events);
        List<String> fired = new ArrayList<>();
        StringWriter trace = new StringWriter();
        OfflineRunner.Outcome o = new OfflineRunner(net, args, library, lines, Optional.empty(), "*")
                .listener(new DispatcherListener() {
                    @Override
                    public void onStatus(StatusEvent e, NetInstance instance) {
                        if (e.kind() == StatusKind.FIRED && e.id().equals(OfflineRunner.TOP_ID)) {
                            e.transition().ifPresent(fired::add);
                        }
                    }
                }).run(Optional.of(trace));
        String end = o.rejected().map(r -> "not started: " + r)
                .orElseGet(() -> o.status().map(s -> "ended " + s + " at " + o.endedAt() + " s"
                        + o.result().map(r -> ", result " + r).orElse("")
                        + o.error().map(err -> ", error " + err).orElse(""))
                        .orElse("did not end"));
        String summary = "Offline run of " + net.name() + " on " + events.getFileName() + ": " + end + "; "
                + fired.size() + (fired.size() == 1 ? " firing" : " firings");
        return new Result(summary, fired, trace.toString());
    }
}
