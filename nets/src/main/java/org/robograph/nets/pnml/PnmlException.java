package org.robograph.nets.pnml;

import java.util.List;

/** A PNML file that cannot be read, or a P/T net that cannot become what was asked; {@link #problems()} says why. */
public final class PnmlException extends RuntimeException {
    private static final long serialVersionUID = 1L;
    private final List<String> problems;

    public PnmlException(String source, List<String> problems) {
        super(source + ": " + String.join("; ", problems));
        this.problems = List.copyOf(problems);
    }

    public PnmlException(String source, String problem, Throwable cause) {
        super(source + ": " + problem, cause);
        this.problems = List.of(problem);
    }

    public List<String> problems() {
        return problems;
    }
}
