package org.robograph.nets.analysis;

import java.nio.file.Files;
import java.nio.file.Path;

/** Finds {@code shared/pnml-samples} (the MCC models, never copied into the repository) above the working directory. */
public final class PnmlSamples {
    private PnmlSamples() {
    }

    /** The folder; throws (so that tests fail, not skip) when it is absent. */
    public static Path folder() {
        for (Path dir = Path.of("").toAbsolutePath(); dir != null; dir = dir.getParent()) {
            Path candidate = dir.resolve("shared").resolve("pnml-samples");
            if (Files.isRegularFile(candidate.resolve("expected.csv"))) {
                return candidate;
            }
        }
        throw new IllegalStateException("no shared/pnml-samples/expected.csv above " + Path.of("").toAbsolutePath()
                + "; the Model Checking Contest samples must be present (CI has them)");
    }
}
