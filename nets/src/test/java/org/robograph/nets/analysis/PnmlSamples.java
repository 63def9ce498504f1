package org.robograph.nets.analysis;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Finds the Model Checking Contest samples (never copied into the repository): {@code $ROBOGRAPH_PNML_SAMPLES},
 * else {@code shared/pnml-samples} above the working directory, else the workplace's {@code /work/shared/pnml-samples}.
 */
public final class PnmlSamples {
    private static final Path WORKPLACE = Path.of("/work/shared/pnml-samples");

    private PnmlSamples() {
    }

    /** The folder; throws (so that tests fail, not skip) when it is absent. */
    public static Path folder() {
        List<Path> tried = new ArrayList<>();
        String configured = System.getenv("ROBOGRAPH_PNML_SAMPLES");
        if (configured != null && !configured.isBlank()) {
            tried.add(Path.of(configured));
        }
        for (Path dir = Path.of("").toAbsolutePath(); dir != null; dir = dir.getParent()) {
            tried.add(dir.resolve("shared").resolve("pnml-samples"));
        }
        tried.add(WORKPLACE);
        for (Path candidate : tried) {
            if (Files.isRegularFile(candidate.resolve("expected.csv"))) {
                return candidate;
            }
        }
        throw new IllegalStateException("Model Checking Contest samples not found (set ROBOGRAPH_PNML_SAMPLES);"
                + " looked for expected.csv in " + tried);
    }
}
