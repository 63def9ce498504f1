package org.robograph.nets.xml;

import java.util.List;
import java.util.stream.Collectors;

/** A net file that cannot be used: malformed, not format version 1, or invalid. Carries every problem found. */
public final class NetFormatException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final transient List<SourceProblem> problems;

    public NetFormatException(List<SourceProblem> problems) {
        super(problems.stream().map(SourceProblem::toString).collect(Collectors.joining("\n")));
        if (problems.isEmpty()) {
            throw new IllegalArgumentException("a NetFormatException needs at least one problem");
        }
        this.problems = List.copyOf(problems);
    }

    /** Every problem of the file, ordered by line and column. */
    public List<SourceProblem> problems() {
        return problems;
    }
}
